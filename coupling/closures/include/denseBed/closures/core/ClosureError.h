#pragma once
// One error type and one message format for every closure: where, what, the value, what is allowed.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace denseBed {

class ClosureError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

namespace closures {

// "drag::Ergun: solidsFraction = 1.2 is outside [0, 1)"
[[noreturn]] inline void throwOutOfRange(const char* where, const char* argument, double value,
                                         const char* allowed) {
    std::ostringstream msg;
    msg.precision(10);
    msg << where << ": " << argument << " = " << value << " is outside " << allowed;
    throw ClosureError(msg.str());
}

// Finite and lo <= x < hi (half-open, the usual range of a volume fraction).
inline void requireInRangeHalfOpen(const char* where, const char* argument, double value, double lo,
                                   double hi, const char* allowed) {
    if (!(value >= lo && value < hi)) throwOutOfRange(where, argument, value, allowed);
}

// Finite and lo <= x <= hi.
inline void requireInRange(const char* where, const char* argument, double value, double lo,
                           double hi, const char* allowed) {
    if (!(value >= lo && value <= hi)) throwOutOfRange(where, argument, value, allowed);
}

// Finite and > 0.
inline void requirePositive(const char* where, const char* argument, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) throwOutOfRange(where, argument, value, "(0, inf)");
}

// Finite and >= 0.
inline void requireNonNegative(const char* where, const char* argument, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) throwOutOfRange(where, argument, value, "[0, inf)");
}

// A result that is not finite is a bug or an input outside the model's range: never hand it on.
inline double requireFinite(const char* where, const char* quantity, double value) {
    if (!std::isfinite(value)) {
        std::ostringstream msg;
        msg << where << ": " << quantity << " evaluated to " << value << " (not finite)";
        throw ClosureError(msg.str());
    }
    return value;
}

}  // namespace closures
}  // namespace denseBed
