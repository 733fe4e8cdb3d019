// The thesis contact law in LIGGGHTS against Table 2.1: head-on collisions recover e_n and the contact
// time T1-12, oblique ones recover e_t (sticking) and the Coulomb limit (sliding), a sphere sliding on
// a wall decelerates at mu g.
#include <cmath>

#include "denseBed/closures/contact/SpringDashpot.h"
#include "support/LiggghtsFixture.h"

#include "fix.h"
#include "modify.h"

namespace ct = denseBed::closures::contact;
using denseBed::test::LiggghtsFixture;

namespace {
constexpr double d = 1.5e-3, rho = 2526.0, kn = 9000.0;
double sphereMass() { return rho * M_PI * d * d * d / 6.0; }
}  // namespace

class SpringDashpotCollision : public LiggghtsFixture {
protected:
    // Runs one step at a time until the pair separates; returns the number of steps in contact.
    int collideAndCountContactSteps(int tagA, int tagB, int maxSteps) {
        int inContact = 0;
        bool touched = false;
        for (int s = 0; s < maxSteps; ++s) {
            cmd("run 1 pre no post no");
            const double* a = x(tagA);
            const double* b = x(tagB);
            const double r = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                       (a[2] - b[2]) * (a[2] - b[2]));
            const bool touching = r < radius(tagA) + radius(tagB);
            if (touching) ++inContact, touched = true;
            if (touched && !touching) break;
        }
        return inContact;
    }
};

TEST_F(SpringDashpotCollision, HeadOnRecoversNormalRestitutionAndContactTime) {
    const double en = 0.97, dt = 5e-7;  // t_c / 99
    granularBox(0.01, 1, kn, en, 0.33, 0.1, dt);
    addSphere(1, -0.8e-3, 0, 0, d, rho, 0.5, 0, 0);
    addSphere(1, 0.8e-3, 0, 0, d, rho, -0.5, 0, 0);
    cmds({"fix integr all nve/sphere", "run 0"});
    const int steps = collideAndCountContactSteps(1, 2, 2000);
    const double m = sphereMass();
    const double tc = ct::normalContactTime(kn, en, ct::reducedMass(m, m));
    EXPECT_NEAR(v(1)[0] / -0.5, en, 0.01 * en);   // within 1% (issue 3)
    EXPECT_NEAR(steps * dt, tc, 0.01 * tc);       // within 1% (Table 2.1 T1-12)
    EXPECT_NEAR(v(1)[0] + v(2)[0], 0.0, 1e-12);   // momentum
}

TEST_F(SpringDashpotCollision, SphereOnWallRecoversRestitutionAndContactTime) {
    const double en = 0.9, dt = 5e-7;
    granularBox(0.01, 1, kn, en, 0.33, 0.1, dt);
    addSphere(1, 0, 0, -0.00120, d, rho, 0, 0, -0.4);
    cmds({"fix integr all nve/sphere",
          "fix walls all wall/pseudo2d axis z lo -0.002 hi 0.002 kn 9000 en 0.9 et 0.33 friction 0.1", "run 0"});
    int inContact = 0;
    bool touched = false;
    for (int s = 0; s < 4000; ++s) {
        cmd("run 1 pre no post no");
        const bool touching = x(1)[2] - (-0.002) < radius(1);
        if (touching) ++inContact, touched = true;
        if (touched && !touching) break;
    }
    const double tc = ct::normalContactTime(kn, en, ct::reducedMassWithWall(sphereMass()));
    EXPECT_NEAR(v(1)[2] / 0.4, en, 0.01 * en);
    EXPECT_NEAR(inContact * dt, tc, 0.01 * tc);
}

// Oblique impacts are measured against a wall, whose normal cannot rotate: between two spheres the
// line of centres turns by ~(tangential displacement)/d during contact, and the normal force (35x the
// tangential one here) then leaks into the tangential impulse by ~10% (measured, not a model error).

// Sticking regime (high friction): the contact-point tangential velocity reverses with factor e_t,
// because T1-11 makes the tangential half-period equal the contact time.
TEST_F(SpringDashpotCollision, ObliqueWallImpactStickingRecoversTangentialRestitution) {
    const double dt = 2e-7;
    for (double et : {0.33, 0.6, 1.0}) {
        TearDown();
        SetUp();
        granularBox(0.01, 1, kn, 0.97, et, 10.0, dt);
        const double vn = 0.5, vt = 0.05, R = 0.5 * d;
        addSphere(1, 0, 0, -0.002 + R + 1e-5, d, rho, vt, 0, -vn);
        cmds({"fix integr all nve/sphere",
              "fix walls all wall/pseudo2d axis z lo -0.002 kn 9000 en 0.97 et " + num(et) + " friction 10",
              "run 0"});
        cmd("run 1000 pre no post no");  // contact lasts 350 steps
        // Contact point velocity v + R omega x n with n = -z: (omega x n)_x = -omega_y.
        const double vtAfter = v(1)[0] - R * omega(1)[1];
        EXPECT_NEAR(vtAfter / vt, -et, 0.01 * et) << "e_t " << et;
        EXPECT_NEAR(v(1)[2] / vn, 0.97, 0.01 * 0.97);
    }
}

// Sticking between two spheres at low speed (small overlap, so the normal hardly turns).
TEST_F(SpringDashpotCollision, ObliquePairImpactStickingRecoversTangentialRestitution) {
    const double et = 0.33, dt = 2e-7;
    granularBox(0.01, 1, kn, 0.97, et, 10.0, dt);
    const double vn = 0.05, vt = 0.005, gap = 1e-6;
    const double t0 = gap / (2 * vn);  // time to touch: offset y so that the impact is head-on
    addSphere(1, -0.5 * (d + gap), -vt * t0, 0, d, rho, vn, vt, 0);
    addSphere(1, 0.5 * (d + gap), vt * t0, 0, d, rho, -vn, -vt, 0);
    cmds({"fix integr all nve/sphere", "run 0"});
    collideAndCountContactSteps(1, 2, 20000);
    const double R = 0.5 * d;
    const double vtAfter = (v(1)[1] - v(2)[1]) + R * (omega(1)[2] + omega(2)[2]);
    EXPECT_NEAR(vtAfter / (2 * vt), -et, 0.02 * et);
}

// Sliding regime (low friction): the tangential impulse is mu times the normal impulse (Coulomb),
// and the normal impulse is (1 + e_n) m v_n.
TEST_F(SpringDashpotCollision, ObliqueWallImpactSlidingObeysCoulombLimit) {
    const double mu = 0.05, en = 0.97, dt = 2e-7, R = 0.5 * d;
    granularBox(0.01, 1, kn, en, 0.33, mu, dt);
    const double vn = 0.5, vt = 0.5;
    addSphere(1, 0, 0, -0.002 + R + 1e-5, d, rho, vt, 0, -vn);
    cmds({"fix integr all nve/sphere",
          "fix walls all wall/pseudo2d axis z lo -0.002 kn 9000 en 0.97 et 0.33 friction 0.05", "run 0"});
    cmd("run 1000 pre no post no");
    const double normalImpulse = v(1)[2] + vn;  // per unit mass
    const double tangentialImpulse = vt - v(1)[0];
    EXPECT_NEAR(normalImpulse, (1 + en) * vn, 0.01 * (1 + en) * vn);
    EXPECT_NEAR(tangentialImpulse / normalImpulse, mu, 0.01 * mu);
    // Friction torque R n x F_t (n = -z, F_t along -x) spins it up: omega_y = (5/2) (tangential impulse)/R.
    EXPECT_NEAR(omega(1)[1], 2.5 * tangentialImpulse / R, 1e-6 * 2.5 * tangentialImpulse / R);
}

// Sliding between two spheres: the same Coulomb ratio. The line of centres turns by ~3e-3 rad while
// the spheres slide past each other, which moves ~F_n * 3e-3 (about 7% of mu F_n) between the x and y
// impulses: 5% tolerance on the ratio, 1% on the normal impulse.
TEST_F(SpringDashpotCollision, ObliquePairImpactSlidingObeysCoulombLimit) {
    const double mu = 0.05, en = 0.97, dt = 2e-7;
    granularBox(0.01, 1, kn, en, 0.33, mu, dt);
    const double vn = 0.05, vt = 0.05, gap = 1e-6;
    const double t0 = gap / (2 * vn);
    addSphere(1, -0.5 * (d + gap), -vt * t0, 0, d, rho, vn, vt, 0);
    addSphere(1, 0.5 * (d + gap), vt * t0, 0, d, rho, -vn, -vt, 0);
    cmds({"fix integr all nve/sphere", "run 0"});
    collideAndCountContactSteps(1, 2, 20000);
    const double normalImpulse = vn - v(1)[0];
    const double tangentialImpulse = vt - v(1)[1];
    EXPECT_NEAR(normalImpulse, (1 + en) * vn, 0.01 * (1 + en) * vn);
    EXPECT_NEAR(tangentialImpulse / normalImpulse, mu, 0.05 * mu);
}

// A sphere sliding without rolling... it is not kept from rolling: it decelerates at mu g while it
// slips (the contact point moves), so the test reads the deceleration over the slipping phase.
TEST_F(SpringDashpotCollision, SphereSlidingOnWallDeceleratesAtMuG) {
    const double mu = 0.3, dt = 1e-6, g = 9.81;
    granularBox(0.01, 1, kn, 0.5, 0.33, mu, dt);
    addSphere(1, -0.005, 0, -0.002 + 0.5 * d - 0.5 * sphereMass() * g / kn, d, rho, 0.2, 0, 0);
    cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
          "fix walls all wall/pseudo2d axis z lo -0.002 kn 9000 en 0.5 et 0.33 friction 0.3",
          "run 2000 pre yes post no"});  // settle the normal contact
    const double v0 = v(1)[0];
    cmd("run 3000 pre no post no");  // 3 ms of sliding: slip lasts 2 v0 / (7 mu g) ~ 19 ms
    const double decel = (v0 - v(1)[0]) / (3000 * dt);
    EXPECT_NEAR(decel, mu * g, 0.01 * mu * g);
}

// The wall fix reports the load each wall carries: a sphere at rest on the floor presses it with m g.
TEST_F(SpringDashpotCollision, WallReportsTheLoadOfARestingSphere) {
    const double dt = 1e-6, g = 9.81;
    granularBox(0.01, 1, kn, 0.5, 0.33, 0.1, dt);
    addSphere(1, 0, 0, -0.002 + 0.5 * d, d, rho, 0, 0, 0);
    cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
          "fix walls all wall/pseudo2d axis z lo -0.002 hi 0.002 kn 9000 en 0.5 et 0.33 friction 0.1",
          "run 20000"});  // e_n = 0.5: the bounce decays within a few contact times
    auto* fix = lmp->modify->fix[lmp->modify->find_fix("walls")];
    EXPECT_NEAR(fix->compute_vector(4), sphereMass() * g, 1e-6 * sphereMass() * g);  // lo wall (f_walls[5])
    EXPECT_DOUBLE_EQ(fix->compute_vector(5), 0.0);                                    // hi wall (f_walls[6])
    EXPECT_DOUBLE_EQ(fix->compute_vector(3), 1.0);                                    // one contact
}
