// Approximate bubble models (models.md §5) against independent numbers: the Case 1 table of
// models.md §5.3 / cases.md §8.4, the Case 2 saturation radius, the exact constant-U_ex solution
// (checked here against the ODE by finite differences), the case ordering and the RK4 order.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "denseBed/closures/bubbles/ApproximateBubbleModels.h"
#include "denseBed/closures/core/ClosureError.h"

using namespace denseBed::closures::bubbles;
using denseBed::ClosureError;
using ::testing::HasSubstr;

namespace {

constexpr double pi = 3.14159265358979323846;

// The small beds of Ch4 (models.md §5.2/§5.3): delta and U_mf for 1/2/3 mm particles.
struct Bed {
    double depth, umf;
};
const Bed beds[3] = {{0.010, 0.58}, {0.015, 1.07}, {0.018, 1.40}};
const double velocities[3] = {10.0, 15.0, 20.0};

BubbleInputs smallBed(double uo, const Bed& bed = beds[1]) {
    BubbleInputs in;
    in.injectionVelocity = uo;
    in.bedDepth = bed.depth;
    in.minFluidizationVelocity = bed.umf;
    return in;
}

struct Case1Row {
    double uo, width, depth, co, tDet, dDet;
};

std::vector<Case1Row> readCase1() {
    std::ifstream in(std::string(DENSEBED_TEST_DATA) + "/bubble_case1_detachment.csv");
    EXPECT_TRUE(in.good());
    std::vector<Case1Row> rows;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string model;
        std::getline(ss, model, ',');
        Case1Row r{};
        char c;
        ss >> r.uo >> c >> r.width >> c >> r.depth >> c >> r.co >> c >> r.tDet >> c >> r.dDet;
        rows.push_back(r);
    }
    return rows;
}

// Detachment of the exact constant-U_ex solution by bisection on S - R_b (independent of RK4).
double exactDetachmentTime(double q, double depth, double uex, double co, double g) {
    double lo = 1e-6, hi = 2.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        const BubbleSample s = bubbleExactConstantExchange(q, depth, uex, co, g, mid);
        (s.centreHeight < s.radius ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

// ---- Case 1: Harrison & Leung ------------------------------------------------------------------

TEST(BubbleCase1, AnalyticAndRk4ReproduceTheTabulatedDetachment) {
    const auto rows = readCase1();
    ASSERT_EQ(rows.size(), 3u);
    for (const auto& r : rows) {
        BubbleInputs in = smallBed(r.uo);
        in.orificeWidth = r.width;
        in.bedDepth = r.depth;
        in.virtualMassCoefficient = r.co;
        const BubbleDetachment a = harrisonLeungAnalytic(in);
        const BubbleDetachment n = bubbleDetachment(BubbleModel::HarrisonLeung, in);
        // The table is printed to 3 decimals: half a unit of the last digit.
        EXPECT_NEAR(a.time, r.tDet, 5e-4) << "U_o = " << r.uo;
        EXPECT_NEAR(a.diameter, r.dDet, 5e-4) << "U_o = " << r.uo;
        EXPECT_NEAR(n.time, r.tDet, 5e-4) << "U_o = " << r.uo;
        EXPECT_NEAR(n.diameter, r.dDet, 5e-4) << "U_o = " << r.uo;
        // RK4 (dt = 1e-4 s) against the analytic solution: stated tolerance 1e-6 relative.
        EXPECT_NEAR(n.time / a.time, 1.0, 1e-6);
        EXPECT_NEAR(n.diameter / a.diameter, 1.0, 1e-6);
        EXPECT_GT(n.steps, 1000);
        EXPECT_EQ(a.steps, 0);
    }
}

TEST(BubbleCase1, AnalyticFormulaByHand) {
    // t_det = (4 C_o/g)^(2/3) (U_o w/pi)^(1/3) at 15 m/s, C_o = 1 (cases.md §8.4), written out here.
    const double t = std::pow(4.0 / 9.81, 2.0 / 3.0) * std::cbrt(15.0 * 0.014 / pi);
    const double d = 2.0 * std::sqrt(15.0 * 0.014 * t / pi);
    const double q = 15.0 * 0.014 * 0.015;
    EXPECT_NEAR(harrisonLeungDetachmentTime(q, 0.015, 1.0), t, 1e-14);
    EXPECT_NEAR(harrisonLeungDetachmentDiameter(q, 0.015, 1.0), d, 1e-14);
    EXPECT_NEAR(injectionFlowRate(smallBed(15.0)), q, 1e-18);
}

TEST(BubbleCase1, IndependentOfBedDepth) {
    // Q/delta = U_o w: neither t_det nor D_det depends on delta (models.md §5.3).
    const BubbleDetachment ref = bubbleDetachment(BubbleModel::HarrisonLeung, smallBed(15.0, beds[1]));
    for (const Bed& b : beds) {
        const BubbleDetachment d = bubbleDetachment(BubbleModel::HarrisonLeung, smallBed(15.0, b));
        EXPECT_NEAR(d.time, ref.time, 1e-10);
        EXPECT_NEAR(d.diameter, ref.diameter, 1e-10);
    }
}

TEST(BubbleCase1, Rk4StaysOnTheAnalyticSolutionEvenWithCoarseSteps) {
    BubbleInputs in = smallBed(20.0);
    const BubbleDetachment a = harrisonLeungAnalytic(in);
    in.timeStep = 2e-3;
    const BubbleDetachment n = bubbleDetachment(BubbleModel::HarrisonLeung, in);
    EXPECT_NEAR(n.time / a.time, 1.0, 1e-6);
    EXPECT_NEAR(n.diameter / a.diameter, 1.0, 1e-6);
}

TEST(BubbleCase1, HistoryFollowsTheAnalyticCurves) {
    const BubbleInputs in = smallBed(10.0);
    std::vector<BubbleSample> h;
    const BubbleDetachment d = bubbleDetachment(BubbleModel::HarrisonLeung, in, &h);
    ASSERT_GT(h.size(), 100u);
    EXPECT_EQ(h.front().time, 0.0);
    EXPECT_EQ(h.front().radius, 0.0);
    const double q = 10.0 * 0.014 / pi;  // Q/(pi delta)
    for (const BubbleSample& s : h) {
        EXPECT_NEAR(s.radius, std::sqrt(q * s.time), 1e-9);            // R_b^2 = Q t/(pi delta)
        EXPECT_NEAR(s.centreHeight, 9.81 * s.time * s.time / 4.0, 1e-9);  // S = g t^2/(4 C_o)
    }
    EXPECT_DOUBLE_EQ(h.back().time, d.time);
    EXPECT_NEAR(h.back().centreHeight, h.back().radius, 1e-12);
    for (std::size_t i = 1; i < h.size(); ++i) EXPECT_GT(h[i].time, h[i - 1].time);
    // The plain call gives the same numbers.
    const BubbleDetachment plain = bubbleDetachment(BubbleModel::HarrisonLeung, in);
    EXPECT_EQ(plain.time, d.time);
    EXPECT_EQ(plain.diameter, d.diameter);
}

TEST(BubbleCase1, SubtractingTheBackgroundFlowLowersQ) {
    BubbleInputs in = smallBed(15.0);
    in.subtractBackgroundFlow = true;
    EXPECT_NEAR(injectionFlowRate(in), (15.0 - 1.07) * 0.014 * 0.015, 1e-15);
    BubbleInputs reduced = smallBed(15.0 - 1.07);
    const BubbleDetachment a = bubbleDetachment(BubbleModel::HarrisonLeung, in);
    const BubbleDetachment b = harrisonLeungAnalytic(reduced);
    EXPECT_NEAR(a.time, b.time, 1e-9);
    EXPECT_LT(a.time, harrisonLeungAnalytic(smallBed(15.0)).time);
}

// ---- Case 2: Zenz --------------------------------------------------------------------------------

TEST(BubbleCase2, RadiusSaturatesAtTheAnalyticMaximum) {
    const BubbleInputs in = smallBed(15.0);  // 2 mm small bed
    const double rMax = 15.0 * 0.014 * 0.015 / (2.0 * pi * 0.015 * 1.07);  // Q/(2 pi delta U_mf)
    EXPECT_NEAR(zenzMaximumRadius(injectionFlowRate(in), 0.015, 1.07), rMax, 1e-15);
    EXPECT_NEAR(rMax, 0.031, 5e-4);  // "R_max = 31 mm" (models.md §5.3)
    // Ignoring detachment, R_b approaches R_max as 1 - r ~ exp(-U_mf t/R_max).
    const BubbleSample late = bubbleStateAt(BubbleModel::Zenz, in, 1.0);
    EXPECT_NEAR(late.radius / rMax, 1.0, 1e-9);
    EXPECT_NEAR(late.radiusRate, 0.0, 1e-9);
    const BubbleSample early = bubbleStateAt(BubbleModel::Zenz, in, 0.05);
    EXPECT_LT(early.radius, rMax);
    EXPECT_GT(early.radius, 0.9 * rMax);
}

TEST(BubbleCase2, ExactSolutionSatisfiesTheOdes) {
    // Central differences of the closed form against Eqs. 4.1/4.2 with U_ex = U_mf.
    const double flow = 15.0 * 0.014 * 0.015, depth = 0.015, umf = 1.07, g = 9.81, co = 1.0;
    const double q = flow / (pi * depth);
    for (double t : {0.002, 0.01, 0.03, 0.06, 0.1, 0.2}) {  // later R_b is saturated to 1e-8
        const double e = 1e-5 * t;
        const BubbleSample m = bubbleExactConstantExchange(flow, depth, umf, co, g, t - e);
        const BubbleSample c = bubbleExactConstantExchange(flow, depth, umf, co, g, t);
        const BubbleSample p = bubbleExactConstantExchange(flow, depth, umf, co, g, t + e);
        const double dA = (p.radius * p.radius - m.radius * m.radius) / (2 * e);
        EXPECT_NEAR(dA / (q - 2.0 * umf * c.radius), 1.0, 1e-6) << "t = " << t;  // Eq. 4.2
        const double dP = (p.radius * p.radius * p.centreVelocity - m.radius * m.radius * m.centreVelocity) / (2 * e);
        EXPECT_NEAR(dP / (g * c.radius * c.radius / co), 1.0, 1e-6) << "t = " << t;  // Eq. 4.1
        const double dS = (p.centreHeight - m.centreHeight) / (2 * e);
        EXPECT_NEAR(dS / c.centreVelocity, 1.0, 1e-6) << "t = " << t;
        const double dR = (p.radius - m.radius) / (2 * e);
        EXPECT_NEAR(dR / c.radiusRate, 1.0, 1e-6) << "t = " << t;
    }
    // Long times: saturated (1 - r ~ exp(-U_mf t/R_max)), the rates of the closed form stay finite.
    const BubbleSample late = bubbleExactConstantExchange(flow, depth, umf, co, g, 5.0);
    EXPECT_NEAR(late.radius, q / (2.0 * umf), 1e-15);
    EXPECT_NEAR(late.radiusRate, 0.0, 1e-15);
    // r -> 1: u = t/tau + 1, G -> u - 11/6, so S' -> (g/C_o)(t - 5 tau/6), tau = R_max/U_mf.
    const double tau = q / (2.0 * umf) / umf;
    EXPECT_NEAR(late.centreVelocity, g / co * (5.0 - 5.0 * tau / 6.0), 1e-9);
    // Small t: the Case 1 solution (leakage negligible while R_b << R_max).
    const BubbleSample s = bubbleExactConstantExchange(flow, depth, umf, co, g, 1e-7);
    EXPECT_NEAR(s.radius / std::sqrt(q * 1e-7), 1.0, 1e-3);
    EXPECT_NEAR(s.centreHeight / (g * 1e-14 / 4.0), 1.0, 1e-3);
}

TEST(BubbleCase2, Rk4MatchesTheExactSolution) {
    for (const Bed& b : beds) {
        for (double uo : velocities) {
            BubbleInputs in = smallBed(uo, b);
            std::vector<BubbleSample> h;
            const BubbleDetachment d = bubbleDetachment(BubbleModel::Zenz, in, &h);
            const double flow = injectionFlowRate(in);
            for (std::size_t i = 0; i < h.size(); i += 50) {
                const BubbleSample e = bubbleExactConstantExchange(flow, b.depth, b.umf, 1.0, 9.81, h[i].time);
                EXPECT_NEAR(h[i].radius, e.radius, 1e-9 * e.radius + 1e-15);
                EXPECT_NEAR(h[i].centreHeight, e.centreHeight, 1e-8 * e.centreHeight + 1e-15);
            }
            const double tExact = exactDetachmentTime(flow, b.depth, b.umf, 1.0, 9.81);
            EXPECT_NEAR(d.time / tExact, 1.0, 1e-8) << "U_o = " << uo << ", delta = " << b.depth;
        }
    }
}

TEST(BubbleCase2, Rk4ConvergesAtFourthOrder) {
    BubbleInputs in = smallBed(15.0);
    const double tExact = exactDetachmentTime(injectionFlowRate(in), 0.015, 1.07, 1.0, 9.81);
    in.timeStep = 5e-4;
    const double e1 = std::fabs(bubbleDetachment(BubbleModel::Zenz, in).time - tExact);
    in.timeStep = 2.5e-4;
    const double e2 = std::fabs(bubbleDetachment(BubbleModel::Zenz, in).time - tExact);
    // Halving dt cuts the error by 2^4 = 16 for a 4th-order method.
    EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2;
    EXPECT_LT(e1 / e2, 22.0) << e1 << " " << e2;
}

TEST(BubbleCase2, DetachesEarlierAndSmallerThanCase1) {
    // models.md §5.3 / cases.md §8.4: Case 2 detaches much earlier than Case 1 (0.08-0.15 s vs
    // 0.195-0.246 s) with much smaller bubbles (0.03-0.13 m vs 0.19-0.30 m).
    for (const Bed& b : beds) {
        for (double uo : velocities) {
            const BubbleInputs in = smallBed(uo, b);
            const BubbleDetachment c1 = bubbleDetachment(BubbleModel::HarrisonLeung, in);
            const BubbleDetachment c2 = bubbleDetachment(BubbleModel::Zenz, in);
            EXPECT_LT(c2.time, c1.time);
            EXPECT_LT(c2.diameter, c1.diameter);
            EXPECT_LT(c2.diameter, 2.0 * zenzMaximumRadius(injectionFlowRate(in), b.depth, b.umf));
            EXPECT_GT(c2.time, 0.06);
            EXPECT_LT(c2.time, 0.16);
            EXPECT_GT(c2.diameter, 0.03);
            EXPECT_LT(c2.diameter, 0.14);
        }
    }
}

// ---- Case 3: Caram & Hsu reading -----------------------------------------------------------------

TEST(BubbleCase3, StartsFromTheStatedInitialConditions) {
    const BubbleInputs in = smallBed(15.0);
    std::vector<BubbleSample> h;
    bubbleDetachment(BubbleModel::CaramHsu, in, &h);
    ASSERT_FALSE(h.empty());
    const double r0 = 0.007;  // w_or/2
    EXPECT_EQ(h.front().time, 0.0);
    EXPECT_DOUBLE_EQ(h.front().radius, r0);
    EXPECT_NEAR(h.front().radiusRate, 15.0 * 0.014 * 0.015 / (2 * pi * r0 * 0.015) - 1.07, 1e-12);
    EXPECT_EQ(h.front().centreHeight, 0.0);
    EXPECT_EQ(h.front().centreVelocity, 0.0);
}

TEST(BubbleCase3, ReadingGivesTheModelsMdNumbersNotTable47) {
    // models.md §5.3 warning: this reading gives t_det ~ 0.11-0.15 s and D ~ 0.07-0.16 m, while the
    // thesis Table 4.7 has 0.19-0.26 s. Replace the closure when the source paper is available.
    // Table 4.7 (models.md §5.3), [bed 1/2/3 mm][U_o 10/15/20 m/s].
    const double table47[3][3] = {{0.21, 0.24, 0.26}, {0.20, 0.23, 0.26}, {0.19, 0.22, 0.25}};
    for (int b = 0; b < 3; ++b) {
        for (int u = 0; u < 3; ++u) {
            const BubbleInputs in = smallBed(velocities[u], beds[b]);
            const BubbleDetachment d = bubbleDetachment(BubbleModel::CaramHsu, in);
            EXPECT_GT(d.time, 0.09);
            EXPECT_LT(d.time, 0.17);
            EXPECT_GT(d.diameter, 0.06);
            EXPECT_LT(d.diameter, 0.17);
            EXPECT_LT(d.time, table47[b][u] - 0.04) << "the reading now reproduces Table 4.7: update docs";
            // Between Case 2 and Case 1 in this reading.
            EXPECT_GT(d.time, bubbleDetachment(BubbleModel::Zenz, in).time);
            EXPECT_LT(d.time, bubbleDetachment(BubbleModel::HarrisonLeung, in).time);
        }
    }
}

TEST(BubbleCase3, Rk4ConvergesAtFourthOrder) {
    BubbleInputs in = smallBed(15.0);
    double t[3];
    const double dts[3] = {4e-4, 2e-4, 1e-4};
    for (int i = 0; i < 3; ++i) {
        in.timeStep = dts[i];
        t[i] = bubbleDetachment(BubbleModel::CaramHsu, in).time;
    }
    const double ratio = (t[0] - t[1]) / (t[1] - t[2]);
    EXPECT_GT(ratio, 12.0);
    EXPECT_LT(ratio, 24.0);
}

TEST(BubbleCase3, AlternativeReadingsAreSelectable) {
    BubbleInputs in = smallBed(15.0);
    const double base = bubbleDetachment(BubbleModel::CaramHsu, in).time;
    in.caramHsuBeta = 0.0;
    const double noBeta = bubbleDetachment(BubbleModel::CaramHsu, in).time;
    EXPECT_NE(base, noBeta);
    in.caramHsuBeta = 1.0;
    in.caramHsuInitialRadiusFactor = 1.0;
    EXPECT_NE(bubbleDetachment(BubbleModel::CaramHsu, in).time, base);
}

// ---- names and errors ----------------------------------------------------------------------------

TEST(BubbleModelNames, RoundTripAndAliases) {
    for (BubbleModel m : allBubbleModels()) EXPECT_EQ(bubbleModelFromName(bubbleModelName(m)), m);
    EXPECT_EQ(bubbleModelFromName("harrisonleung"), BubbleModel::HarrisonLeung);
    EXPECT_EQ(bubbleModelFromName("Case2"), BubbleModel::Zenz);
    EXPECT_EQ(bubbleModelFromName("case3"), BubbleModel::CaramHsu);
    try {
        bubbleModelFromName("Davidson");
        FAIL() << "no throw";
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("Davidson"));
        EXPECT_THAT(e.what(), HasSubstr("HarrisonLeung, Zenz, CaramHsu"));
    }
}

TEST(BubbleModelErrors, MessagesNameArgumentAndRange) {
    auto message = [](BubbleModel m, const BubbleInputs& in) {
        try {
            bubbleDetachment(m, in);
        } catch (const ClosureError& e) {
            return std::string(e.what());
        }
        return std::string("no throw");
    };
    BubbleInputs in = smallBed(-1.0);
    EXPECT_THAT(message(BubbleModel::HarrisonLeung, in), HasSubstr("injectionVelocity = -1 is outside (0, inf)"));
    in = smallBed(15.0);
    in.bedDepth = 0.0;
    EXPECT_THAT(message(BubbleModel::Zenz, in), HasSubstr("bedDepth = 0 is outside (0, inf)"));
    in = smallBed(15.0);
    in.minFluidizationVelocity = 0.0;
    EXPECT_THAT(message(BubbleModel::Zenz, in), HasSubstr("minFluidizationVelocity = 0 is outside (0, inf)"));
    EXPECT_EQ(message(BubbleModel::HarrisonLeung, in), "no throw");  // Case 1 needs no U_mf
    in = smallBed(15.0);
    in.timeStep = 3.0;
    EXPECT_THAT(message(BubbleModel::Zenz, in), HasSubstr("timeStep = 3 is outside (0, maxTime)"));
    in = smallBed(15.0);
    in.maxTime = 0.05;
    EXPECT_THAT(message(BubbleModel::HarrisonLeung, in), HasSubstr("no detachment"));
    in = smallBed(1.0);
    in.subtractBackgroundFlow = true;
    EXPECT_THAT(message(BubbleModel::Zenz, in), HasSubstr("injectionVelocity = 1 is outside (1.07, inf)"));
    in = smallBed(15.0);
    in.caramHsuAlpha = 0.0;
    EXPECT_THAT(message(BubbleModel::CaramHsu, in), HasSubstr("caramHsuAlpha = 0 is outside (0, inf)"));
    EXPECT_THROW(zenzMaximumRadius(1e-3, 0.015, 0.0), ClosureError);
    EXPECT_THROW(bubbleExactConstantExchange(1e-3, 0.015, 1.0, 1.0, 9.81, -1.0), ClosureError);
    EXPECT_THROW(bubbleStateAt(BubbleModel::Zenz, smallBed(15.0), -0.1), ClosureError);
}
