#pragma once
// Argument parsing for denseBed's LIGGGHTS styles: parsed once, in the constructor, with one message
// format that names the style, the keyword, what it expects and what it got, e.g.
//   Fix wall/pseudo2d (id walls): keyword 'en' expects a number in (0, 1], got '1.3'
#include <string>

namespace LAMMPS_NS {
class Error;
}

namespace denseBed::liggghts {

class ArgReader {
public:
    // label: "Fix wall/pseudo2d (id walls)" or "Pair gran/springdashpot"; args from index `first`.
    ArgReader(LAMMPS_NS::Error* error, std::string label, int narg, char** arg, int first);

    bool more() const { return index_ < narg_; }
    // The next keyword (advances).
    std::string keyword();
    // The value after `key`, as a number in [lo, hi] (or (lo, hi] when loOpen), described by `range`.
    double number(const std::string& key, double lo, double hi, const char* range, bool loOpen = false);
    // The value after `key`, as a positive integer.
    int integer(const std::string& key, int lo, int hi);
    // The value after `key`, as a word out of `choices` ("x|y|z").
    std::string word(const std::string& key, const char* choices);
    // The value after `key`, as any word.
    std::string anyWord(const std::string& key);

    [[noreturn]] void fail(const std::string& message) const;
    [[noreturn]] void unknownKeyword(const std::string& key, const char* valid) const;

private:
    const char* next(const std::string& key, const char* expects);

    LAMMPS_NS::Error* error_;
    std::string label_;
    int narg_;
    char** arg_;
    int index_;
};

}  // namespace denseBed::liggghts
