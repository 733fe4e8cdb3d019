#include "denseBed/closures/bubbles/ApproximateBubbleModels.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <sstream>

#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::closures::bubbles {

namespace {

using State = std::array<double, 4>;

std::string lower(const std::string& s) {
    std::string out = s;
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// ---- exact constant-U_ex solution: the series and closed forms (derivation in the header) -----

// f(u) = u - 1 + exp(-u), u = -ln(1 - r): t/tau = -ln(1-r) - r.
double fOfU(double u) {
    if (u < 0.5) {  // series sum_{k>=2} (-u)^k/k!, no cancellation
        double term = u * u / 2.0, sum = 0.0;
        for (int k = 2; k < 60 && std::fabs(term) > 1e-18 * std::fabs(sum); ++k) {
            sum += term;
            term *= -u / (k + 1);
        }
        return sum;
    }
    return u + std::expm1(-u);
}

// Solve f(u) = y for u >= 0 (f convex, increasing): Newton safeguarded by the bracket
// sqrt(2y) <= u <= y + 1 (from u^2/2 - u^3/6 <= f(u) <= u^2/2 and f(u) >= u - 1).
double solveU(double y) {
    if (y <= 0.0) return 0.0;
    double lo = std::sqrt(2.0 * y), hi = y + 1.0;
    double u = std::min(hi, std::sqrt(2.0 * y) + y);
    for (int it = 0; it < 200; ++it) {
        const double f = fOfU(u) - y;
        if (f > 0.0) hi = std::min(hi, u); else lo = std::max(lo, u);
        const double df = -std::expm1(-u);
        double next = u - f / df;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::fabs(next - u) <= 1e-15 * u) return next;
        u = next;
    }
    return u;
}

// G(r) = sum_{k>=4} r^k/k = -ln(1-r) - r - r^2/2 - r^3/3.
double gOfR(double r, double u) {
    if (r < 0.5) {
        double p = r * r * r * r, sum = 0.0;
        for (int k = 4; k < 200; ++k) {
            const double term = p / k;
            sum += term;
            if (term < 1e-18 * sum) break;
            p *= r;
        }
        return sum;
    }
    return u - r - r * r / 2.0 - r * r * r / 3.0;
}

// Li2(x) = sum x^k/k^2 for 0 <= x <= 0.5.
double dilogSeries(double x) {
    double p = x, sum = 0.0;
    for (int k = 1; k < 200; ++k) {
        const double term = p / (double(k) * k);
        sum += term;
        if (term < 1e-18 * sum) break;
        p *= x;
    }
    return sum;
}

// H(r) = int_0^r G(s)/(s(1-s)) ds = sum_{n>=4} (r^n/n)(H_n - H_3)
//      = Li2(r) + u^2/2 + r^2/6 + 5r/6 - 11u/6.
double hOfR(double r, double u) {
    if (r < 0.5) {
        double p = r * r * r * r, harmonic = 0.25, sum = 0.0;  // harmonic = H_n - H_3
        for (int n = 4; n < 400; ++n) {
            const double term = p / n * harmonic;
            sum += term;
            if (term < 1e-18 * sum) break;
            p *= r;
            harmonic += 1.0 / (n + 1);
        }
        return sum;
    }
    const double x = std::exp(-u);  // 1 - r, exact
    // Li2(r) = pi^2/6 - ln(r) ln(1-r) - Li2(1-r)
    const double li2 = pi * pi / 6.0 + std::log(r) * u - dilogSeries(x);
    return li2 + 0.5 * u * u + r * r / 6.0 + 5.0 * r / 6.0 - 11.0 * u / 6.0;
}

// ---- model set-up ------------------------------------------------------------------------------

void validate(BubbleModel model, const BubbleInputs& in, const char* where) {
    requirePositive(where, "injectionVelocity", in.injectionVelocity);
    requirePositive(where, "orificeWidth", in.orificeWidth);
    requirePositive(where, "bedDepth", in.bedDepth);
    if (model == BubbleModel::HarrisonLeung)
        requireNonNegative(where, "minFluidizationVelocity", in.minFluidizationVelocity);
    else
        requirePositive(where, "minFluidizationVelocity", in.minFluidizationVelocity);
    requirePositive(where, "virtualMassCoefficient", in.virtualMassCoefficient);
    requirePositive(where, "gravity", in.gravity);
    requirePositive(where, "maxTime", in.maxTime);
    requirePositive(where, "timeStep", in.timeStep);
    if (!(in.timeStep < in.maxTime)) throwOutOfRange(where, "timeStep", in.timeStep, "(0, maxTime)");
    if (in.maxTime / in.timeStep > 1.0e8)
        throwOutOfRange(where, "timeStep", in.timeStep, "[maxTime/1e8, maxTime) (at most 1e8 steps)");
    if (model == BubbleModel::CaramHsu) {
        requirePositive(where, "caramHsuAlpha", in.caramHsuAlpha);
        if (!std::isfinite(in.caramHsuBeta))
            throwOutOfRange(where, "caramHsuBeta", in.caramHsuBeta, "(-inf, inf)");
        requirePositive(where, "caramHsuInitialRadiusFactor", in.caramHsuInitialRadiusFactor);
    }
    if (in.subtractBackgroundFlow && !(in.injectionVelocity > in.minFluidizationVelocity)) {
        std::ostringstream allowed;
        allowed.precision(10);
        allowed << "(" << in.minFluidizationVelocity
                << ", inf) (U_o > U_mf when subtractBackgroundFlow is set)";
        throwOutOfRange(where, "injectionVelocity", in.injectionVelocity, allowed.str().c_str());
    }
}

struct Problem {
    BubbleModel model;
    double q;       // Q/(pi delta) [m^2/s]
    double uex;     // constant U_ex of Cases 1/2; U_mf for Case 3
    double g, co;
    double alpha, beta;
    double t0;      // start time
    State y0;       // start state: Cases 1/2 (A, P, S, unused), Case 3 (R, R', S, S')
};

double radiusOf(const Problem& p, const State& y) {
    return p.model == BubbleModel::CaramHsu ? y[0] : std::sqrt(y[0]);
}

// Case 3: d2R_b/dt2 from U_ex = U_mf[1 + (alpha R R'' + beta R'^2)/(g R)] and Eq. 4.2
// (U_ex = Q/(2 pi R delta) - R'). Caram & Hsu (1986) / Nieuwland et al. (1996) as READ in
// models.md §5.3 [T-R lo]; does not reproduce thesis Table 4.7. Replace here for another reading.
double caramHsuRadiusAcceleration(const Problem& p, double r, double v) {
    // alpha R'' = (g/U_mf)[Q/(2 pi R delta) - R' - U_mf] - beta R'^2/R
    return ((p.g / p.uex) * (p.q / (2.0 * r) - v - p.uex) - p.beta * v * v / r) / p.alpha;
}

// Right-hand side. Cases 1/2 in the conservative variables A = R^2, P = R^2 S' of Eqs. 4.1/4.2;
// Case 3 in (R, R', S, S') as in models.md §5.3.
State rhs(const Problem& p, const State& y) {
    State d{};
    if (p.model == BubbleModel::CaramHsu) {
        const double r = y[0], v = y[1], w = y[3];
        if (!(r > 0.0) || !std::isfinite(r))
            throw ClosureError("bubbles::bubbleDetachment(CaramHsu): the bubble radius R_b = " +
                               std::to_string(r) +
                               " left (0, inf) before detachment (collapse, or timeStep too large; check the inputs)");
        d[0] = v;
        d[1] = caramHsuRadiusAcceleration(p, r, v);
        d[2] = w;
        // Eq. 4.1 expanded: S'' = g/C_o - 2 R' S'/R
        d[3] = p.g / p.co - 2.0 * v * w / r;
        return d;
    }
    const double a = y[0];
    if (!(a > 0.0) || !std::isfinite(a))
        throw ClosureError("bubbles::bubbleDetachment: R_b^2 = " + std::to_string(a) +
                           " left (0, inf) (internal error)");
    d[0] = p.q - 2.0 * p.uex * std::sqrt(a);  // Eq. 4.2 / (pi delta)
    d[1] = p.g * a / p.co;                    // Eq. 4.1: d/dt(R^2 S') = g R^2 / C_o
    d[2] = y[1] / a;                          // S' = P / R^2
    d[3] = 0.0;
    return d;
}

State rk4Step(const Problem& p, const State& y, double h) {
    auto axpy = [](const State& a, double s, const State& b) {
        State r;
        for (int i = 0; i < 4; ++i) r[i] = a[i] + s * b[i];
        return r;
    };
    const State k1 = rhs(p, y);
    const State k2 = rhs(p, axpy(y, 0.5 * h, k1));
    const State k3 = rhs(p, axpy(y, 0.5 * h, k2));
    const State k4 = rhs(p, axpy(y, h, k3));
    State out;
    for (int i = 0; i < 4; ++i) out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return out;
}

double gap(const Problem& p, const State& y) { return y[2] - radiusOf(p, y); }  // S - R_b

BubbleSample sampleOf(const Problem& p, double t, const State& y) {
    BubbleSample s;
    s.time = t;
    if (p.model == BubbleModel::CaramHsu) {
        s.radius = y[0];
        s.radiusRate = y[1];
        s.centreHeight = y[2];
        s.centreVelocity = y[3];
    } else {
        const State d = rhs(p, y);
        s.radius = std::sqrt(y[0]);
        s.radiusRate = d[0] / (2.0 * s.radius);
        s.centreHeight = y[2];
        s.centreVelocity = d[2];
    }
    return s;
}

Problem setUp(BubbleModel model, const BubbleInputs& in, const char* where) {
    validate(model, in, where);
    const double flow = injectionFlowRate(in);
    Problem p;
    p.model = model;
    p.q = flow / (pi * in.bedDepth);
    p.g = in.gravity;
    p.co = in.virtualMassCoefficient;
    p.alpha = in.caramHsuAlpha;
    p.beta = in.caramHsuBeta;
    p.y0 = State{};
    if (model == BubbleModel::CaramHsu) {
        p.uex = in.minFluidizationVelocity;
        p.t0 = 0.0;
        const double r0 = in.caramHsuInitialRadiusFactor * in.orificeWidth;
        p.y0 = State{r0, p.q / (2.0 * r0) - p.uex, 0.0, 0.0};  // models.md §5.3 initial conditions
        return p;
    }
    p.uex = model == BubbleModel::Zenz ? in.minFluidizationVelocity : 0.0;
    // Singular start: begin at t0 = 1e-2 t_det,Case1 on the exact constant-U_ex solution.
    double t0 = 1.0e-2 * std::min(harrisonLeungDetachmentTime(flow, in.bedDepth, p.co, p.g), in.maxTime);
    for (int tries = 0; tries < 40; ++tries, t0 *= 0.1) {
        const BubbleSample e = bubbleExactConstantExchange(flow, in.bedDepth, p.uex, p.co, p.g, t0);
        if (e.centreHeight < e.radius) {
            p.t0 = t0;
            p.y0 = State{e.radius * e.radius, e.radius * e.radius * e.centreVelocity, e.centreHeight, 0.0};
            return p;
        }
    }
    throw ClosureError(std::string(where) +
                       ": the bubble detaches immediately (S >= R_b at t -> 0); check the inputs");
}

// Root of phi(h) = gap(rk4Step(y, h)) in (0, dt], phi(0) < 0 <= phi(dt): Illinois regula falsi.
double locateDetachment(const Problem& p, const State& y, double dt) {
    double a = 0.0, fa = gap(p, y);
    double b = dt, fb = gap(p, rk4Step(p, y, dt));
    if (fb == 0.0) return b;
    int side = 0;
    for (int it = 0; it < 200; ++it) {
        const double c = (a * fb - b * fa) / (fb - fa);
        const double fc = gap(p, rk4Step(p, y, c));
        if (fc == 0.0 || std::fabs(b - a) < 1e-15 * dt) return c;
        if ((fc > 0.0) == (fb > 0.0)) {
            b = c;
            fb = fc;
            if (side == -1) fa *= 0.5;
            side = -1;
        } else {
            a = c;
            fa = fc;
            if (side == 1) fb *= 0.5;
            side = 1;
        }
        if (std::fabs(fc) < 1e-15 * std::max(1e-300, std::fabs(y[2]) + radiusOf(p, y))) return c;
    }
    return 0.5 * (a + b);
}

}  // namespace

// ---- names ---------------------------------------------------------------------------------------

const char* bubbleModelName(BubbleModel model) {
    switch (model) {
        case BubbleModel::HarrisonLeung: return "HarrisonLeung";
        case BubbleModel::Zenz: return "Zenz";
        case BubbleModel::CaramHsu: return "CaramHsu";
    }
    return "unknown";
}

BubbleModel bubbleModelFromName(const std::string& name) {
    const std::string n = lower(name);
    if (n == "harrisonleung" || n == "case1") return BubbleModel::HarrisonLeung;
    if (n == "zenz" || n == "case2") return BubbleModel::Zenz;
    if (n == "caramhsu" || n == "case3") return BubbleModel::CaramHsu;
    throw ClosureError("bubbles::bubbleModelFromName: model = '" + name +
                       "' is unknown (valid: HarrisonLeung, Zenz, CaramHsu; aliases Case1, Case2, Case3)");
}

std::vector<BubbleModel> allBubbleModels() {
    return {BubbleModel::HarrisonLeung, BubbleModel::Zenz, BubbleModel::CaramHsu};
}

// ---- analytic pieces -----------------------------------------------------------------------------

// Q = U_o w_or delta (models.md §5.2), optionally minus the background U_mf w_or delta [?].
double injectionFlowRate(const BubbleInputs& in) {
    const char* where = "bubbles::injectionFlowRate";
    requirePositive(where, "injectionVelocity", in.injectionVelocity);
    requirePositive(where, "orificeWidth", in.orificeWidth);
    requirePositive(where, "bedDepth", in.bedDepth);
    double u = in.injectionVelocity;
    if (in.subtractBackgroundFlow) {
        requireNonNegative(where, "minFluidizationVelocity", in.minFluidizationVelocity);
        u -= in.minFluidizationVelocity;
        if (!(u > 0.0)) {
            std::ostringstream allowed;
            allowed.precision(10);
            allowed << "(" << in.minFluidizationVelocity
                    << ", inf) (U_o > U_mf when subtractBackgroundFlow is set)";
            throwOutOfRange(where, "injectionVelocity", in.injectionVelocity, allowed.str().c_str());
        }
    }
    return u * in.orificeWidth * in.bedDepth;
}

// Harrison & Leung, U_ex = 0: R^2 = Q t/(pi delta), S = g t^2/(4 C_o); models.md §5.3 [I].
double harrisonLeungDetachmentTime(double flowRate, double bedDepth, double virtualMassCoefficient,
                                   double gravity) {
    const char* where = "bubbles::harrisonLeungDetachmentTime";
    requirePositive(where, "flowRate", flowRate);
    requirePositive(where, "bedDepth", bedDepth);
    requirePositive(where, "virtualMassCoefficient", virtualMassCoefficient);
    requirePositive(where, "gravity", gravity);
    return std::pow(4.0 * virtualMassCoefficient / gravity, 2.0 / 3.0) *
           std::cbrt(flowRate / (pi * bedDepth));
}

// D_det = 2 sqrt(Q t_det/(pi delta)); models.md §5.3 [I].
double harrisonLeungDetachmentDiameter(double flowRate, double bedDepth,
                                       double virtualMassCoefficient, double gravity) {
    const double t = harrisonLeungDetachmentTime(flowRate, bedDepth, virtualMassCoefficient, gravity);
    return 2.0 * std::sqrt(flowRate * t / (pi * bedDepth));
}

BubbleDetachment harrisonLeungAnalytic(const BubbleInputs& in) {
    validate(BubbleModel::HarrisonLeung, in, "bubbles::harrisonLeungAnalytic");
    const double flow = injectionFlowRate(in);
    BubbleDetachment d;
    d.time = harrisonLeungDetachmentTime(flow, in.bedDepth, in.virtualMassCoefficient, in.gravity);
    d.diameter = harrisonLeungDetachmentDiameter(flow, in.bedDepth, in.virtualMassCoefficient, in.gravity);
    d.radius = 0.5 * d.diameter;
    d.steps = 0;
    return d;
}

// Zenz saturation: dR/dt = 0 in Eq. 4.2 -> R_max = Q/(2 pi delta U_mf); models.md §5.3.
double zenzMaximumRadius(double flowRate, double bedDepth, double exchangeVelocity) {
    const char* where = "bubbles::zenzMaximumRadius";
    requirePositive(where, "flowRate", flowRate);
    requirePositive(where, "bedDepth", bedDepth);
    requirePositive(where, "exchangeVelocity", exchangeVelocity);
    return flowRate / (2.0 * pi * bedDepth * exchangeVelocity);
}

BubbleSample bubbleExactConstantExchange(double flowRate, double bedDepth, double exchangeVelocity,
                                         double virtualMassCoefficient, double gravity, double time) {
    const char* where = "bubbles::bubbleExactConstantExchange";
    requirePositive(where, "flowRate", flowRate);
    requirePositive(where, "bedDepth", bedDepth);
    requireNonNegative(where, "exchangeVelocity", exchangeVelocity);
    requirePositive(where, "virtualMassCoefficient", virtualMassCoefficient);
    requirePositive(where, "gravity", gravity);
    requireNonNegative(where, "time", time);
    const double q = flowRate / (pi * bedDepth);
    const double k = gravity / virtualMassCoefficient;
    BubbleSample s;
    s.time = time;
    if (time == 0.0) return s;  // R_b = S = S' = 0; dR_b/dt is infinite: reported as 0
    if (exchangeVelocity == 0.0) {  // Case 1 (models.md §5.3)
        s.radius = std::sqrt(q * time);
        s.radiusRate = q / (2.0 * s.radius);
        s.centreHeight = k * time * time / 4.0;
        s.centreVelocity = k * time / 2.0;
        return s;
    }
    const double rMax = q / (2.0 * exchangeVelocity);
    const double tau = rMax / exchangeVelocity;
    const double u = solveU(time / tau);  // u = -ln(1 - r)
    const double r = -std::expm1(-u);
    s.radius = rMax * r;
    s.radiusRate = exchangeVelocity * std::exp(-u) / r;  // U_ex (1 - r)/r
    s.centreVelocity = k * tau * gOfR(r, u) / (r * r);
    s.centreHeight = k * tau * tau * hOfR(r, u);
    requireFinite(where, "R_b", s.radius);
    requireFinite(where, "S", s.centreHeight);
    return s;
}

// ---- RK4 -----------------------------------------------------------------------------------------

BubbleDetachment bubbleDetachment(BubbleModel model, const BubbleInputs& in,
                                  std::vector<BubbleSample>* history) {
    const char* where = "bubbles::bubbleDetachment";
    const Problem p = setUp(model, in, where);
    const double dt = in.timeStep;
    if (history) {
        if (p.t0 > 0.0) history->push_back(BubbleSample{});  // t = 0, R_b = S = 0
        history->push_back(sampleOf(p, p.t0, p.y0));
    }
    State y = p.y0;
    double t = p.t0;
    for (long n = 0;; ++n) {
        if (t >= in.maxTime) {
            std::ostringstream msg;
            msg << where << "(" << bubbleModelName(model) << "): no detachment (S = R_b) before maxTime = "
                << in.maxTime << " s (R_b = " << radiusOf(p, y) << " m, S = " << y[2]
                << " m); increase maxTime or check the inputs";
            throw ClosureError(msg.str());
        }
        const State next = rk4Step(p, y, dt);
        if (gap(p, next) >= 0.0) {
            const double h = locateDetachment(p, y, dt);
            const State yd = rk4Step(p, y, h);
            BubbleDetachment d;
            d.time = requireFinite(where, "t_det", t + h);
            d.radius = requireFinite(where, "R_b(t_det)", radiusOf(p, yd));
            d.diameter = 2.0 * d.radius;
            d.steps = n + 1;
            if (history) history->push_back(sampleOf(p, d.time, yd));
            return d;
        }
        y = next;
        t = p.t0 + (n + 1) * dt;
        for (double v : y) requireFinite(where, "the state", v);
        if (history) history->push_back(sampleOf(p, t, y));
    }
}

BubbleSample bubbleStateAt(BubbleModel model, const BubbleInputs& in, double time) {
    const char* where = "bubbles::bubbleStateAt";
    requireNonNegative(where, "time", time);
    const Problem p = setUp(model, in, where);
    if (time <= p.t0) {
        if (model == BubbleModel::CaramHsu) return sampleOf(p, 0.0, p.y0);
        return bubbleExactConstantExchange(injectionFlowRate(in), in.bedDepth, p.uex, p.co, p.g, time);
    }
    const double span = time - p.t0;
    const long n = std::max(1L, static_cast<long>(std::ceil(span / in.timeStep - 1e-9)));
    if (n > 100000000L) throwOutOfRange(where, "time", time, "[0, 1e8 timeStep]");
    const double h = span / n;
    State y = p.y0;
    for (long i = 0; i < n; ++i) {
        y = rk4Step(p, y, h);
        for (double v : y) requireFinite(where, "the state", v);
    }
    return sampleOf(p, time, y);
}

}  // namespace denseBed::closures::bubbles
