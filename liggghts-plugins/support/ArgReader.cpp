#include "support/ArgReader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "error.h"

namespace denseBed::liggghts {

ArgReader::ArgReader(LAMMPS_NS::Error* error, std::string label, int narg, char** arg, int first)
    : error_(error), label_(std::move(label)), narg_(narg), arg_(arg), index_(first) {}

void ArgReader::fail(const std::string& message) const {
    const std::string text = label_ + ": " + message;
    error_->all(__FILE__, __LINE__, text.c_str());
    std::abort();  // Error::all does not return
}

void ArgReader::unknownKeyword(const std::string& key, const char* valid) const {
    fail("unknown keyword '" + key + "' (valid: " + valid + ")");
}

std::string ArgReader::keyword() { return arg_[index_++]; }

const char* ArgReader::next(const std::string& key, const char* expects) {
    if (index_ >= narg_) fail("keyword '" + key + "' expects " + expects + ", got nothing");
    return arg_[index_++];
}

double ArgReader::number(const std::string& key, double lo, double hi, const char* range, bool loOpen) {
    const std::string expects = std::string("a number in ") + range;
    const char* text = next(key, expects.c_str());
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text, &end);
    const bool inRange = loOpen ? (v > lo && v <= hi) : (v >= lo && v <= hi);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v) || !inRange)
        fail("keyword '" + key + "' expects " + expects + ", got '" + text + "'");
    return v;
}

int ArgReader::integer(const std::string& key, int lo, int hi) {
    std::ostringstream expects;
    expects << "an integer in [" << lo << ", " << hi << "]";
    const char* text = next(key, expects.str().c_str());
    char* end = nullptr;
    const long v = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || v < lo || v > hi)
        fail("keyword '" + key + "' expects " + expects.str() + ", got '" + text + "'");
    return static_cast<int>(v);
}

std::string ArgReader::word(const std::string& key, const char* choices) {
    const std::string expects = std::string("one of ") + choices;
    const std::string w = next(key, expects.c_str());
    std::stringstream ss(choices);
    std::string c;
    while (std::getline(ss, c, '|'))
        if (c == w) return w;
    fail("keyword '" + key + "' expects " + expects + ", got '" + w + "'");
}

std::string ArgReader::anyWord(const std::string& key) { return next(key, "a word"); }

}  // namespace denseBed::liggghts
