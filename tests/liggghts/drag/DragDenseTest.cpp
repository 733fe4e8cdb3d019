// fix drag/dense against the closures: terminal velocities from the drag law's own force balance, the
// exact exponential update (stable and exact at DEM steps 10x and 100x the relaxation time m/K, where the
// explicit force blows up), first-step parity with K (u - v) - V grad p for every law, local gas
// fields from a per-particle provider, and the stored drag as the reaction the gas needs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "denseBed/cfdDem/GasFieldProvider.h"
#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/drag/DragLaws.h"
#include "styles/fix_drag_dense.h"
#include "support/LiggghtsFixture.h"

#include "modify.h"

namespace drag = denseBed::closures::drag;
using denseBed::closures::sphereVolume;
using denseBed::test::LiggghtsFixture;

namespace {
constexpr double rhoP = 2526.0, g = 9.81;

struct Gas {
    double eps = 1.0;
    double rho = 1.2, mu = 1.8e-5;
    double sauter = 0.0;  // 0: own diameter
};

// K = 3 pi mu d eps F at slip `slip`, from the closure alone.
double closureK(const drag::DragLawEntry& law, const Gas& gas, double d, double slip, double epsI = -1.0) {
    const double phi = 1.0 - gas.eps;
    const auto s = drag::DragState::polydisperse(phi, epsI < 0.0 ? phi : epsI, slip, d,
                                                 gas.sauter > 0.0 ? gas.sauter : d, gas.rho, gas.mu);
    return drag::particleDragCoefficient(s, law.evaluate(s).F);
}

// Terminal slip s with K(s) s = W (the net non-drag force), by bisection on the closure's F.
double terminalSlip(const drag::DragLawEntry& law, const Gas& gas, double d, double W) {
    double lo = 0.0, hi = 1e-3;
    while (closureK(law, gas, d, hi) * hi < W) hi *= 2.0;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (closureK(law, gas, d, mid) * mid < W ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

class DragDense : public LiggghtsFixture {
protected:
    // A 2 cm x 2 cm x 1 m periodic box (z is the flow direction): the particle never meets a wall.
    void tallBox(double dt) {
        cmds({"atom_style granular", "atom_modify map array", "boundary p p p", "newton off",
              "communicate single vel yes", "units si", "region box block -0.01 0.01 -0.01 0.01 -0.5 0.5 units box",
              "create_box 1 box", "neighbor 0.0005 bin", "neigh_modify delay 0",
              "fix m1 all property/global kn peratomtypepair 1 9000",
              "fix m2 all property/global coefficientRestitution peratomtypepair 1 0.97",
              "fix m3 all property/global coefficientRestitutionTangential peratomtypepair 1 0.33",
              "fix m4 all property/global coefficientFriction peratomtypepair 1 0.1",
              "pair_style gran/springdashpot", "pair_coeff * *", "timestep " + num(dt)});
    }
    std::string gasArgs(const Gas& gas, double uz) const {
        return " gasVelocity 0 0 " + num(uz) + " voidFraction " + num(gas.eps) + " gasDensity " + num(gas.rho) +
               " gasViscosity " + num(gas.mu) + " sauterDiameter " + num(gas.sauter);
    }
    LAMMPS_NS::FixDragDense* dragFix(const char* id = "drag") const {
        return static_cast<LAMMPS_NS::FixDragDense*>(lmp->modify->fix[lmp->modify->find_fix(id)]);
    }
    // Half-step velocities around the last step, from the end-of-step state (velocity Verlet):
    // v_{n-1/2} = v_n - dt/2 f_n/m and v_{n+1/2} = v_n + dt/2 f_n/m, with f_n the force of that step.
    void halfSteps(int tag, double dt, double before[3], double after[3]) const {
        const int i = local(tag);
        for (int c = 0; c < 3; ++c) {
            const double kick = 0.5 * dt * lmp->atom->f[i][c] / lmp->atom->rmass[i];
            before[c] = lmp->atom->v[i][c] - kick;
            after[c] = lmp->atom->v[i][c] + kick;
        }
    }

    struct Terminal {
        double expectedSlip, slip, tau, dt;
    };
    // One particle of diameter d from rest in the upflow u = (1 + 0.1) s_t (it rises at 0.1 s_t), with
    // the DEM step dt = dtOverTau * m/K(s_t), for `taus` relaxation times (at least `minSteps` steps).
    Terminal runToTerminal(const char* law, const Gas& gas, double d, double dtOverTau, double taus,
                           double gradPz = 0.0, const char* integration = "exponential", int minSteps = 50) {
        const auto entry = drag::findDragLaw(law);
        const double m = rhoP * sphereVolume(d);
        const double W = m * g + sphereVolume(d) * gradPz;  // gravity and -V grad p, both along -z
        const double s = terminalSlip(entry, gas, d, W);
        const double tau = m / closureK(entry, gas, d, s);
        const double dt = dtOverTau * tau;
        const double uz = 1.1 * s;
        tallBox(dt);
        addSphere(1, 0, 0, 0, d, rhoP, 0, 0, 0);
        cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
              std::string("fix drag all drag/dense model ") + law + gasArgs(gas, uz) + " pressureGradient 0 0 " +
                  num(gradPz) + " integration " + integration});
        const int steps = std::max(minSteps, static_cast<int>(std::ceil(taus / dtOverTau)));
        cmd("run " + std::to_string(steps));
        return {s, uz - v(1)[2], tau, dt};
    }
};

// Terminal velocity from the force balance K(s) s = m g (Ergun/Wen-Yu and polydisperse Beetstra, in a
// fluidized-bed void fraction and a single particle in free space), DEM step tau/20.
TEST_F(DragDense, ReachesTerminalVelocityOfTheForceBalance) {
    struct Case {
        const char* law;
        double eps, sauter;
    };
    for (const Case& c : {Case{"ErgunWenYu", 0.6, 0.0}, Case{"ErgunWenYu", 1.0, 0.0},
                          Case{"BeetstraPolydisperse", 0.6, 2.0e-3}, Case{"BeetstraPolydisperse", 1.0, 0.0},
                          Case{"ErgunWenYu", 0.9, 0.0}, Case{"KochHill", 0.6, 0.0}}) {
        TearDown();
        SetUp();
        Gas gas;
        gas.eps = c.eps;
        gas.sauter = c.sauter;
        const Terminal t = runToTerminal(c.law, gas, 1.5e-3, 0.05, 40.0);
        const double error = std::fabs(t.slip - t.expectedSlip) / t.expectedSlip;
        EXPECT_LT(error, 0.005) << c.law << " eps " << c.eps;
        EXPECT_LT(error, 1e-9) << c.law << " eps " << c.eps;  // measured: round-off
        EXPECT_GT(v(1)[2], 0.0) << c.law;  // it rises at 0.1 s_t
        std::printf("[ terminal ] %-22s eps %.2f  <d> %.1e: s_t %.6f m/s, tau %.4f s, rel. error %.2e\n", c.law, c.eps,
                    c.sauter, t.expectedSlip, t.tau, error);
    }
}

// With a pressure gradient the balance is K s = m g + V dp/dz: buoyancy enters as -V_p grad p.
TEST_F(DragDense, PressureGradientEntersAsMinusVolumeTimesGradient) {
    Gas gas;
    gas.eps = 0.6;
    const double gradPz = -10000.0;  // Pa/m, pressure falling upwards: lifts the particle
    const Terminal t = runToTerminal("ErgunWenYu", gas, 1.5e-3, 0.05, 40.0, gradPz);
    EXPECT_LT(std::fabs(t.slip - t.expectedSlip) / t.expectedSlip, 1e-9);
    TearDown();
    SetUp();
    const Terminal none = runToTerminal("ErgunWenYu", gas, 1.5e-3, 0.05, 40.0);
    EXPECT_LT(t.slip, 0.9 * none.slip);  // 10^4 Pa/m carries 40% of the weight (rho_p g = 24780 Pa/m)
}

// DEM steps 10x and 100x the relaxation time m/K: the exponential update is stable and still exact.
// A 10 um glass particle (tau ~ 1 ms), where m/K < dt really happens in a dense bed.
TEST_F(DragDense, StableAndExactAtStepsLongerThanRelaxationTime) {
    for (const char* law : {"ErgunWenYu", "BeetstraPolydisperse"}) {
        for (double eps : {0.6, 1.0}) {
            for (double ratio : {10.0, 100.0}) {
                TearDown();
                SetUp();
                Gas gas;
                gas.eps = eps;
                const Terminal t = runToTerminal(law, gas, 10e-6, ratio, 100.0 * ratio, 0.0, "exponential", 100);
                ASSERT_TRUE(std::isfinite(t.slip));
                const double error = std::fabs(t.slip - t.expectedSlip) / t.expectedSlip;
                EXPECT_LT(error, 0.005) << law << " eps " << eps << " dt/tau " << ratio;
                EXPECT_LT(error, 1e-9) << law << " eps " << eps << " dt/tau " << ratio;
                std::printf("[ stiff    ] %-22s eps %.1f dt = %5.0f tau (%.3g s): rel. error %.2e\n", law, eps, ratio,
                            t.dt, error);
            }
        }
    }
}

// The contrast: the explicit force K (u - v) at dt = 10 tau amplifies the velocity error ~9x a step.
TEST_F(DragDense, ExplicitForceBlowsUpAtStepsLongerThanRelaxationTime) {
    const auto law = drag::findDragLaw("ErgunWenYu");
    Gas gas;
    gas.eps = 0.6;
    const double d = 10e-6, m = rhoP * sphereVolume(d);
    const double s = terminalSlip(law, gas, d, m * g);
    const double tau = m / closureK(law, gas, d, s), dt = 10.0 * tau;
    tallBox(dt);
    addSphere(1, 0, 0, 0, d, rhoP, 0, 0, 0);
    cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
          "fix drag all drag/dense model ErgunWenYu" + gasArgs(gas, 1.1 * s) + " integration explicit"});
    // Step by step, stopping before the velocity overflows (the fix would then stop the run).
    double worst = 0.0;
    int steps = 0;
    for (; steps < 60; ++steps) {
        cmd("run 1 pre no post no");
        ASSERT_GE(local(1), 0) << "particle lost";
        const double slip = 1.1 * s - v(1)[2];
        worst = std::isfinite(slip) ? std::max(worst, std::fabs(slip - s) / s) : 1e300;
        if (!(worst < 1e3)) break;
    }
    EXPECT_GT(worst, 1e3) << "explicit drag at dt = 10 tau should diverge";
    std::printf("[ explicit ] dt = 10 tau: |slip - s_t|/s_t = %.3g after %d steps\n", worst, steps + 1);
}

// The same explicit force at a small step agrees with the exponential update (same terminal velocity).
TEST_F(DragDense, ExplicitAtSmallStepReachesTheSameTerminalVelocity) {
    Gas gas;
    gas.eps = 0.6;
    const Terminal t = runToTerminal("ErgunWenYu", gas, 1.5e-3, 0.05, 40.0, 0.0, "explicit");
    EXPECT_LT(std::fabs(t.slip - t.expectedSlip) / t.expectedSlip, 1e-9);
}

// Exactness of one step: the half-step velocities relax as v_inf + (v - v_inf) e^{-K dt/m}, with
// v_inf = u_g + F_other/K and K the closure's at the half-step slip (over dt/2 from v_0 in a run's set-up).
TEST_F(DragDense, HalfStepVelocitiesRelaxExactly) {
    const auto law = drag::findDragLaw("BeetstraPolydisperse");
    Gas gas;
    gas.eps = 0.55;
    gas.sauter = 1.2e-3;
    const double d = 1.5e-3, dt = 0.05;  // ~ 0.3 tau
    const double u[3] = {0.2, -0.1, 1.5}, gradP[3] = {30.0, 0.0, -6000.0};
    tallBox(dt);
    addSphere(1, 0, 0, 0, d, rhoP, 0.3, 0.1, -0.2);
    cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
          "fix drag all drag/dense model BeetstraPolydisperse gasVelocity " + num(u[0]) + " " + num(u[1]) + " " +
              num(u[2]) + " voidFraction 0.55 sauterDiameter 1.2e-3 pressureGradient " + num(gradP[0]) + " " +
              num(gradP[1]) + " " + num(gradP[2]),
          "run 1"});
    const double m = mass(1), V = sphereVolume(d);
    const double other[3] = {-V * gradP[0], -V * gradP[1], -m * g - V * gradP[2]};
    {
        // The run's set-up force covers the first half kick only: v_0 relaxes over dt/2.
        const double v0[3] = {0.3, 0.1, -0.2}, w0[3] = {u[0] - v0[0], u[1] - v0[1], u[2] - v0[2]};
        const double K0 = closureK(law, gas, d, std::sqrt(w0[0] * w0[0] + w0[1] * w0[1] + w0[2] * w0[2]));
        double before[3], after[3];
        halfSteps(1, dt, before, after);
        for (int c = 0; c < 3; ++c) {
            const double vInf = u[c] + other[c] / K0;
            const double expected = vInf + (v0[c] - vInf) * std::exp(-K0 * 0.5 * dt / m);
            EXPECT_NEAR(before[c], expected, 1e-12 * (std::fabs(expected) + std::fabs(vInf))) << "component " << c;
        }
    }
    for (int step = 0; step < 3; ++step) {
        cmd("run 1 pre no post no");
        ASSERT_GE(local(1), 0) << "particle lost";
        double before[3], after[3];
        halfSteps(1, dt, before, after);
        const double w[3] = {u[0] - before[0], u[1] - before[1], u[2] - before[2]};
        const double K = closureK(law, gas, d, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
        const int i = local(1);
        EXPECT_NEAR(dragFix()->dragCoefficient()[i], K, 1e-12 * K);
        for (int c = 0; c < 3; ++c) {
            const double vInf = u[c] + other[c] / K;
            const double expected = vInf + (before[c] - vInf) * std::exp(-K * dt / m);
            EXPECT_NEAR(after[c], expected, 1e-12 * (std::fabs(expected) + std::fabs(vInf))) << "component " << c;
        }
    }
}

// Parity with the closure, every law: at rest (explicit, no other force) the fix's force is
// K (u - v) - V grad p to 1e-12, in the Ergun and the Wen-Yu branch.
TEST_F(DragDense, FirstStepForceEqualsClosureForEveryLaw) {
    const double d = 1.5e-3, u[3] = {0.3, -0.2, 1.0}, gradP[3] = {100.0, -50.0, -8000.0};
    for (const auto& law : drag::dragLawTable()) {
        for (double eps : {0.6, 0.9}) {
            TearDown();
            SetUp();
            tallBox(1e-5);
            addSphere(1, 0, 0, 0, d, rhoP, 0, 0, 0);
            cmds({std::string("fix drag all drag/dense model ") + law.name + " gasVelocity 0.3 -0.2 1.0 voidFraction " +
                      num(eps) + " sauterDiameter 2e-3 pressureGradient 100 -50 -8000 integration explicit",
                  "run 0"});
            Gas gas;
            gas.eps = eps;
            gas.sauter = 2e-3;
            const double K = closureK(law, gas, d, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
            const double V = sphereVolume(d);
            const int i = local(1);
            for (int c = 0; c < 3; ++c) {
                const double expected = K * u[c] - V * gradP[c];
                EXPECT_NEAR(lmp->atom->f[i][c], expected, 1e-12 * std::fabs(expected)) << law.name << " eps " << eps;
                EXPECT_NEAR(dragFix()->dragForce()[i][c], K * u[c], 1e-12 * std::fabs(K * u[c])) << law.name;
                EXPECT_NEAR(dragFix()->compute_vector(c), K * u[c], 1e-12 * std::fabs(K * u[c])) << law.name;
            }
            EXPECT_NEAR(dragFix()->dragCoefficient()[i], K, 1e-12 * K) << law.name;
        }
    }
}

// The coupling's provider: every particle sees its own eps_g, u_g, grad p, species fraction and Sauter
// mean (local mixture, not global constants).
TEST_F(DragDense, PerParticleProviderGivesLocalDrag) {
    tallBox(1e-5);
    const double d[3] = {1.5e-3, 2.5e-3, 3.5e-3};
    for (int k = 0; k < 3; ++k) addSphere(1, -0.006 + 0.006 * k, 0, 0, d[k], rhoP, 0.01 * k, 0, -0.1 * k);
    cmds({"fix drag all drag/dense model BeetstraPolydisperseCubic integration explicit", "run 0"});
    denseBed::cfdDem::PerParticleGasField field;
    field.enableSauterDiameter(true);
    field.enableSpeciesSolidsFraction(true);
    field.resize(lmp->atom->nlocal);
    const double eps[3] = {0.45, 0.7, 0.95}, sauter[3] = {2.0e-3, 0.0, 3.0e-3};
    for (int tag = 1; tag <= 3; ++tag) {
        const int i = local(tag), k = tag - 1;
        field.velocity()[3 * i + 0] = 0.1 * k;
        field.velocity()[3 * i + 1] = 0.0;
        field.velocity()[3 * i + 2] = 1.0 + 0.5 * k;
        field.pressureGradient()[3 * i + 0] = 0.0;
        field.pressureGradient()[3 * i + 1] = 10.0 * k;
        field.pressureGradient()[3 * i + 2] = -5000.0 * (k + 1);
        field.voidFraction()[i] = eps[k];
        field.gasDensity()[i] = 1.2 + 0.1 * k;
        field.gasViscosity()[i] = 1.8e-5;
        field.speciesSolidsFraction()[i] = 0.5 * (1.0 - eps[k]);
        field.sauterDiameter()[i] = sauter[k];
    }
    dragFix()->setGasFieldProvider(&field);
    cmd("run 0");
    const auto law = drag::findDragLaw("BeetstraPolydisperseCubic");
    for (int tag = 1; tag <= 3; ++tag) {
        const int i = local(tag), k = tag - 1;
        Gas gas;
        gas.eps = eps[k];
        gas.rho = 1.2 + 0.1 * k;
        gas.sauter = sauter[k];
        const double* vel = lmp->atom->v[i];
        const double w[3] = {0.1 * k - vel[0], -vel[1], 1.0 + 0.5 * k - vel[2]};
        const double K = closureK(law, gas, d[k], std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]),
                                  0.5 * (1.0 - eps[k]));
        const double V = sphereVolume(d[k]);
        const double gp[3] = {0.0, 10.0 * k, -5000.0 * (k + 1)};
        for (int c = 0; c < 3; ++c) {
            const double expected = K * w[c] - V * gp[c];
            EXPECT_NEAR(lmp->atom->f[i][c], expected, 1e-12 * (std::fabs(expected) + 1e-20)) << "particle " << tag;
        }
    }
    dragFix()->setGasFieldProvider(nullptr);  // back to the uniform field of the keywords
    EXPECT_EQ(dragFix()->gasFieldProvider().describe(), "uniform");
}

// The stored drag is the reaction the gas needs: per particle, the momentum the particle got over the
// step minus gravity and -V grad p; summed, the fix's global vector (and extract()).
TEST_F(DragDense, StoredDragIsTheReactionTheGasNeeds) {
    const double dt = 2e-3;
    tallBox(dt);
    const double d[4] = {1.5e-3, 2.5e-3, 3.5e-3, 1.5e-3};
    for (int k = 0; k < 4; ++k) addSphere(1, -0.0075 + 0.005 * k, 0, 0, d[k], rhoP, 0.005 * (k - 1.5), -0.02, 0.3 - 0.2 * k);
    cmds({"fix integr all nve/sphere", "fix grav all gravity 9.81 vector 0 0 -1",
          "fix drag all drag/dense model ErgunWenYu gasVelocity 0 0 1.2 voidFraction 0.5 pressureGradient 0 0 -12000",
          "run 20"});
    auto* fix = dragFix();
    int dim = -1;
    EXPECT_EQ(fix->extract("dragForce", dim), static_cast<void*>(fix->dragForce()));
    EXPECT_EQ(dim, 2);
    EXPECT_EQ(fix->extract("dragCoefficient", dim), static_cast<const void*>(fix->dragCoefficient()));
    EXPECT_EQ(dim, 1);
    EXPECT_EQ(fix->extract("nothing", dim), nullptr);

    double total[3] = {0.0, 0.0, 0.0}, momentum[3] = {0.0, 0.0, 0.0};
    for (int tag = 1; tag <= 4; ++tag) {
        double before[3], after[3];
        ASSERT_GE(local(tag), 0) << "particle lost";
        halfSteps(tag, dt, before, after);
        const int i = local(tag);
        const double m = mass(tag), V = sphereVolume(d[tag - 1]);
        const double other[3] = {0.0, 0.0, -m * g + V * 12000.0};
        for (int c = 0; c < 3; ++c) {
            const double fromGas = m * (after[c] - before[c]) / dt - other[c];  // drag impulse / dt
            EXPECT_NEAR(fix->dragForce()[i][c], fromGas, 1e-9 * m * g) << "particle " << tag;
            total[c] += fix->dragForce()[i][c];
            momentum[c] += fromGas;
        }
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(fix->compute_vector(c), total[c], 1e-14 * (std::fabs(total[c]) + 1e-6));
        EXPECT_NEAR(momentum[c], total[c], 1e-9 * std::fabs(total[2]));
    }
    EXPECT_GT(total[2], 0.0);  // upflow: the gas pushes the particles up and gets the reaction down
}

// The uniform provider itself: stride-0 views of the keyword values, range checks as errors.
TEST(DragGasField, UniformProviderServesOneValueForAll) {
    denseBed::cfdDem::UniformGasField field;
    field.setVelocity(1, 2, 3);
    field.setVoidFraction(0.4);
    field.setPressureGradient(0, 0, -100);
    denseBed::cfdDem::ParticleView particles;
    particles.count = 1000;
    const auto view = field.fields(particles);
    EXPECT_EQ(view.velocity[999][2], 3.0);
    EXPECT_EQ(view.voidFraction[500], 0.4);
    EXPECT_EQ(view.pressureGradient[7][2], -100.0);
    EXPECT_FALSE(view.speciesSolidsFraction.known());
    EXPECT_EQ(view.sauterDiameter[3], 0.0);
    EXPECT_THROW(field.setVoidFraction(1.5), denseBed::ClosureError);
    EXPECT_THROW(field.setVoidFraction(0.0), denseBed::ClosureError);
    EXPECT_THROW(field.setGasViscosity(-1.0), denseBed::ClosureError);
    denseBed::cfdDem::PerParticleGasField perParticle;
    perParticle.resize(3);
    EXPECT_THROW(perParticle.fields(particles), denseBed::ClosureError);  // filled for 3, asked for 1000
}
