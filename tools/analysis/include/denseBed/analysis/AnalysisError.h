#pragma once
// One error type for the analysis toolkit: unreadable or inconsistent inputs. Messages name the file,
// the line or field, and what was expected ("run/dump.1000:17: column 'z': expected a number, got 'x'").
#include <stdexcept>
#include <string>

namespace denseBed::analysis {

class AnalysisError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "file:line: what" (line <= 0: "file: what").
[[noreturn]] void throwInputError(const std::string& file, long line, const std::string& what);

}  // namespace denseBed::analysis
