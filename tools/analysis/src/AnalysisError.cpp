#include "denseBed/analysis/AnalysisError.h"

namespace denseBed::analysis {

void throwInputError(const std::string& file, long line, const std::string& what) {
    std::string msg = file;
    if (line > 0) msg += ":" + std::to_string(line);
    msg += ": " + what;
    throw AnalysisError(msg);
}

}  // namespace denseBed::analysis
