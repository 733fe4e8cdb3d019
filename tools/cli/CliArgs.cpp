#include "CliArgs.h"

#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace denseBed::cli {

CliArgs::CliArgs(const std::string& command, int argc, char** argv, std::set<std::string> flags)
    : command_(command) {
    for (int i = 0; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) != 0 || a.size() < 3)
            throw UsageError("denseBed " + command_ + ": unexpected argument '" + a +
                             "' (options are --name value; see --help)");
        std::string name = a.substr(2);
        if (flags.count(name)) {
            flags_.insert(name);
            continue;
        }
        if (i + 1 >= argc)
            throw UsageError("denseBed " + command_ + ": option --" + name + " expects a value");
        values_[name] = argv[++i];
    }
}

static double parseNumber(const std::string& command, const std::string& name, const std::string& text) {
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0')
        throw UsageError("denseBed " + command + ": option --" + name + " expects a number, got '" + text + "'");
    return v;
}

double CliArgs::number(const std::string& name, double fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : parseNumber(command_, name, it->second);
}

double CliArgs::number(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw UsageError("denseBed " + command_ + ": option --" + name + " is required");
    return parseNumber(command_, name, it->second);
}

std::vector<double> CliArgs::numbers(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw UsageError("denseBed " + command_ + ": option --" + name + " is required");
    std::vector<double> out;
    std::stringstream ss(it->second);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(parseNumber(command_, name, item));
    if (out.empty())
        throw UsageError("denseBed " + command_ + ": option --" + name + " expects comma-separated numbers");
    return out;
}

std::vector<double> CliArgs::numbers(const std::string& name, const std::vector<double>& fallback) const {
    return has(name) ? numbers(name) : fallback;
}

std::string CliArgs::word(const std::string& name, const std::string& fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
}

void CliArgs::rejectUnknown(const std::set<std::string>& known) const {
    for (const auto& kv : values_)
        if (!known.count(kv.first))
            throw UsageError("denseBed " + command_ + ": unknown option --" + kv.first + " (see --help)");
}

void Table::print(bool csv) const {
    if (csv) {
        auto line = [](const std::vector<std::string>& cells) {
            for (size_t i = 0; i < cells.size(); ++i) std::cout << (i ? "," : "") << cells[i];
            std::cout << '\n';
        };
        line(header_);
        for (const auto& r : rows_) line(r);
        return;
    }
    std::vector<size_t> width(header_.size());
    for (size_t i = 0; i < header_.size(); ++i) width[i] = header_[i].size();
    for (const auto& r : rows_)
        for (size_t i = 0; i < r.size() && i < width.size(); ++i) width[i] = std::max(width[i], r[i].size());
    auto line = [&](const std::vector<std::string>& cells) {
        for (size_t i = 0; i < cells.size(); ++i)
            std::cout << (i ? "  " : "") << std::setw(static_cast<int>(width[i])) << cells[i];
        std::cout << '\n';
    };
    line(header_);
    size_t total = 0;
    for (size_t w : width) total += w + 2;
    std::cout << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
    for (const auto& r : rows_) line(r);
}

std::string fmt(double value, int significant) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", significant, value);
    return buf;
}

}  // namespace denseBed::cli
