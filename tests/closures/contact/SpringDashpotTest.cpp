// Spring-dashpot parameters against the thesis tables (Table 4.3 k_t), the reference values of
// models.md §2.6, and an independent integration of the damped contact.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>

#include "denseBed/closures/contact/SpringDashpot.h"
#include "denseBed/closures/core/ClosureError.h"

using namespace denseBed::closures::contact;
using ::testing::HasSubstr;

namespace {
double glassMass(double d) { return 2526.0 * M_PI * d * d * d / 6.0; }
}  // namespace

// Thesis Table 4.3 (k_n = 7000/10000/19000 N/m) and Table 2.5 (9000 N/m), e_n = 0.97, e_t = 0.33.
// Printed to 0.1 N/m (Table 2.5: 1 N/m).
TEST(ClosuresContact, TangentialStiffnessThesisTables) {
    EXPECT_NEAR(tangentialStiffness(7000, 0.97, 0.33), 2248.9, 0.05);
    EXPECT_NEAR(tangentialStiffness(10000, 0.97, 0.33), 3212.7, 0.05);
    EXPECT_NEAR(tangentialStiffness(19000, 0.97, 0.33), 6104.1, 0.05);
    EXPECT_NEAR(tangentialStiffness(9000, 0.97, 0.33), 2891.0, 0.5);
    EXPECT_NEAR(tangentialStiffness(9000, 0.97, 1.00), 2571.2, 0.05);  // models.md §2.6 (e_t = 1 reading of Table 2.5)
}

// models.md §2.6 reference table (m_ab = m/2), to the 4 digits printed there.
TEST(ClosuresContact, DampingAndContactTimeReferenceTable) {
    struct Row { double d, kn, et, etaN, etaT, tc; };
    const Row rows[] = {{1.0e-3, 7000, 0.33, 1.319e-3, 1.372e-2, 3.05e-5},
                        {1.5e-3, 9000, 0.33, 2.748e-3, 2.858e-2, 4.95e-5},
                        {2.0e-3, 10000, 0.33, 4.460e-3, 4.638e-2, 7.23e-5},
                        {2.5e-3, 5000, 0.33, 4.407e-3, 4.583e-2, 1.43e-4},
                        {3.0e-3, 19000, 0.33, 1.129e-2, 1.175e-1, 9.63e-5}};
    for (const auto& r : rows) {
        const double m = glassMass(r.d);
        const double mab = reducedMass(m, m);
        const auto p = springDashpot(r.kn, 0.97, r.et, 0.1, mab);
        EXPECT_NEAR(p.normalDamping, r.etaN, 6e-4 * r.etaN) << r.d;
        EXPECT_NEAR(p.tangentialDamping, r.etaT, 6e-4 * r.etaT) << r.d;
        EXPECT_NEAR(p.normalContactTime, r.tc, 4e-3 * r.tc) << r.d;
        // T1-11 makes the tangential and normal periods equal.
        EXPECT_NEAR(p.tangentialContactTime, p.normalContactTime, 1e-12 * p.normalContactTime);
    }
    EXPECT_NEAR(maximumOverlap(9000, reducedMass(glassMass(1.5e-3), glassMass(1.5e-3)), 1.0), 15.7e-6, 0.05e-6);
    // Particle-wall: m_ab = m, so t_c is sqrt(2) times the pair value (models.md §2.5).
    const double m = glassMass(1.5e-3);
    EXPECT_NEAR(normalContactTime(9000, 0.97, reducedMassWithWall(m)) / normalContactTime(9000, 0.97, reducedMass(m, m)),
                std::sqrt(2.0), 1e-12);
}

// Independent check: integrate m x'' = -k x - eta x' through one contact (RK4, 1e5 steps) and
// measure the restitution and the duration.
TEST(ClosuresContact, IntegratedCollisionRecoversRestitutionAndDuration) {
    const double m = glassMass(1.5e-3), mab = reducedMass(m, m), kn = 9000;
    for (double en : {0.5, 0.9, 0.97}) {
        const double eta = normalDamping(en, kn, mab);
        const double tc = normalContactTime(kn, en, mab);
        const int steps = 100000;
        const double dt = 1.2 * tc / steps;
        double x = 0.0, v = 1.0, t = 0.0;  // x = overlap, v = approach speed
        auto acc = [&](double xx, double vv) { return (-kn * xx - eta * vv) / mab; };
        for (int i = 0; i < steps && !(x < 0.0 && t > 0.0); ++i) {
            const double k1x = v, k1v = acc(x, v);
            const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
            const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
            const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
            const double xn = x + dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
            const double vn = v + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            if (xn < 0.0) {  // separation inside this step: interpolate linearly
                const double f = x / (x - xn);
                t += f * dt;
                v = v + f * (vn - v);
                x = -1.0;
                break;
            }
            x = xn, v = vn, t += dt;
        }
        EXPECT_NEAR(-v, en, 1e-4) << "e_n " << en;
        EXPECT_NEAR(t, tc, 1e-4 * tc) << "e_n " << en;
    }
}

TEST(ClosuresContact, RecommendedStepAndZeroRestitution) {
    EXPECT_DOUBLE_EQ(recommendedTimeStep(4.95e-5), 4.95e-5 / 20.0);
    EXPECT_DOUBLE_EQ(normalDamping(0.0, 9000, 2e-6), 2.0 * std::sqrt(2e-6 * 9000));  // T1-3, critical damping
}

TEST(ClosuresContact, BadInputNamesArgumentAndRange) {
    using denseBed::ClosureError;
    try {
        normalDamping(1.3, 9000, 1e-6);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("contact::normalDamping: normalRestitution = 1.3 is outside [0, 1]"));
    }
    try {
        tangentialStiffness(-5, 0.97, 0.33);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("normalStiffness = -5 is outside (0, inf)"));
    }
    try {
        springDashpot(9000, 0.97, 0.33, -0.1, 1e-6);
        FAIL();
    } catch (const ClosureError& e) {
        EXPECT_THAT(e.what(), HasSubstr("friction = -0.1 is outside [0, inf)"));
    }
    EXPECT_THROW(reducedMass(0.0, 1.0), ClosureError);
}

// T1-16 / T1-17 by hand: sticking below the Coulomb limit, sliding above it with the reset displacement.
TEST(ClosuresContact, TangentialForceStickingAndSliding) {
    double s[3] = {1e-6, 0.0, 0.0};
    const double vt[3] = {0.0, 0.01, 0.0};
    double ft[3];
    // k_t |s| = 2.891e-3 N, eta_t v_t = 2.858e-4 N; |F_t| = 2.905e-3 < mu |F_n| = 0.1 * 0.05 N: sticking.
    EXPECT_FALSE(denseBed::closures::contact::tangentialForce(s, vt, 2891.4, 2.858e-2, 0.1, -0.05, ft));
    EXPECT_DOUBLE_EQ(ft[0], -2891.4e-6);
    EXPECT_DOUBLE_EQ(ft[1], -2.858e-4);
    EXPECT_DOUBLE_EQ(s[0], 1e-6);
    // mu |F_n| = 0.1 * 0.01 = 1e-3 N < |F_t|: sliding along -v_t, k_t |s| reset to 1e-3 N.
    EXPECT_TRUE(denseBed::closures::contact::tangentialForce(s, vt, 2891.4, 2.858e-2, 0.1, 0.01, ft));
    EXPECT_NEAR(ft[0], 0.0, 1e-18);
    EXPECT_NEAR(ft[1], -1e-3, 1e-15);
    EXPECT_NEAR(s[1] * 2891.4, 1e-3, 1e-15);
    EXPECT_NEAR(s[0], 0.0, 1e-18);
}
