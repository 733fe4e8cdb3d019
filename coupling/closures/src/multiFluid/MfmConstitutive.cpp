// N-species MFM constitutive functions, mfm-closures.md §4-§9 (per-cell algorithm §7.7).
// Every matrix and vector here has the fixed maximum size maxSpecies (no heap allocation).
#include "denseBed/closures/multiFluid/MfmConstitutive.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "denseBed/closures/core/Constants.h"

namespace denseBed::closures::multiFluid {

namespace {

constexpr const char* where = "multiFluid::multiFluidClosures";

using BorderedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxSpecies + 1, maxSpecies + 1>;

[[noreturn]] void throwIndexed(const char* name, int i, double value, const char* allowed) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s[%d]", name, i);
    throwOutOfRange(where, buf, value, allowed);
}

[[noreturn]] void throwNotPositiveDefinite(const char* system) {
    throw ClosureError(std::string(where) + ": the " + system +
                       " is not positive definite (Cholesky failed); the cell state is outside the model");
}

void checkInput(const MfmInput& in) {
    const int N = in.numberOfSpecies;
    if (!(N >= 1 && N <= maxSpecies)) throwOutOfRange(where, "numberOfSpecies", N, "[1, 8]");
    double total = 0.0;
    for (int i = 0; i < N; ++i) {
        if (!(in.diameter[i] > 0.0) || !std::isfinite(in.diameter[i]))
            throwIndexed("diameter", i, in.diameter[i], "(0, inf)");
        if (!(in.density[i] > 0.0) || !std::isfinite(in.density[i]))
            throwIndexed("density", i, in.density[i], "(0, inf)");
        if (!(in.solidsFraction[i] >= 0.0 && in.solidsFraction[i] < 1.0))
            throwIndexed("solidsFraction", i, in.solidsFraction[i], "[0, 1)");
        total += in.solidsFraction[i];
        for (int j = 0; j < N; ++j) {
            const double e = in.restitution[i][j];
            if (!(e >= 0.0 && e <= 1.0)) {
                char buf[48];
                std::snprintf(buf, sizeof buf, "restitution[%d][%d]", i, j);
                throwOutOfRange(where, buf, e, "[0, 1]");
            }
            if (std::abs(e - in.restitution[j][i]) > 1e-12) {
                std::ostringstream msg;
                msg.precision(10);
                msg << where << ": restitution[" << i << "][" << j << "] = " << e << " differs from restitution["
                    << j << "][" << i << "] = " << in.restitution[j][i] << " (e_ij must be symmetric)";
                throw ClosureError(msg.str());
            }
        }
    }
    if (!(in.maxPacking > 0.0 && in.maxPacking < 1.0)) throwOutOfRange(where, "maxPacking", in.maxPacking, "(0, 1)");
    if (!(total < in.maxPacking)) {
        std::ostringstream allowed;
        allowed.precision(10);
        allowed << "[0, maxPacking = " << in.maxPacking << ")";
        throwOutOfRange(where, "solidsFraction (sum over species)", total, allowed.str().c_str());
    }
    requirePositive(where, "granularTemperature", in.granularTemperature);
    requireFinite(where, "velocityDivergence", in.velocityDivergence);
    if (in.options.sonineDiffusion != 1 && in.options.sonineDiffusion != 2)
        throwOutOfRange(where, "options.sonineDiffusion", in.options.sonineDiffusion, "{1, 2}");
    requirePositive(where, "options.viscositySonineFactor", in.options.viscositySonineFactor);
    requirePositive(where, "options.conductivitySonineFactor", in.options.conductivitySonineFactor);
    if (!in.radialDistribution.g0 || !in.radialDistribution.dg0 || !in.radialDistribution.reducedExcessFreeEnergy)
        throw ClosureError(std::string(where) + ": radialDistribution has a null function (use findRadialDistribution)");
}

void resizeResult(int N, MfmResult& r) {
    r.numberOfSpecies = N;
    for (SpeciesVector* v :
         {&r.particleMass, &r.numberDensity, &r.partialPressure, &r.shearFactor, &r.conductionFactor,
          &r.thermalFactor, &r.dufourFactor, &r.shearCoefficient, &r.kineticViscosity, &r.partialShearViscosity,
          &r.compressionWorkExcess, &r.temperatureCoefficient, &r.speciesTemperature, &r.partialBulkViscosity,
          &r.dufourCoefficient, &r.thermalForce, &r.excessChemicalPotential, &r.thermalDiffusion,
          &r.thermalDiffusionFull})
        v->setZero(N);
    for (SpeciesMatrix* M : {&r.contactValue, &r.energyExchange, &r.frictionOperator, &r.friction,
                             &r.frictionFirstApproximation, &r.chemicalPotentialHessian,
                             &r.thermodynamicForceMatrix, &r.diffusion})
        M->setZero(N, N);
    r.activeSpecies = 0;
    r.totalNumberDensity = r.solidsFraction = 0.0;
    r.pressure = 0.0;
    r.kineticShearViscosity = r.collisionalShearViscosity = r.shearViscosity = 0.0;
    r.clippedSpeciesTemperatures = 0;
    r.collisionalBulkViscosity = r.nonEquipartitionBulkViscosity = r.bulkViscosity = 0.0;
    r.kineticConductivity = r.collisionalConductivity = r.conductivity = 0.0;
    r.dissipationRate = r.dissipationDivergenceCoefficient = r.dissipation = 0.0;
    r.excessFreeEnergy = r.chemicalPotentialRestitution = 0.0;
    r.hasMixtureDiffusion = false;
}

// F^ex/theta = A(xi) L(eps) + B(xi) A_s(eps) and its first and second derivatives with respect to the
// size moments xi_0..xi_3 (mfm-closures.md eq. 4.4-4.5; mfm_reference.py free_energy_parts).
struct FreeEnergy {
    double Phi;
    double dPhi[4];
    double d2Phi[4][4];
};

FreeEnergy freeEnergy(const double xi[4], double eps, double As, double g0, double dg0) {
    const double M0 = xi[0], M1 = xi[1], M2 = xi[2], M3 = xi[3];
    const double A = M0 + M1 * M2 / M3 - 2.0 * M2 * M2 * M2 / (M3 * M3);
    const double B = 0.5 * (M1 * M2 / M3 + M2 * M2 * M2 / (M3 * M3));
    const double dA[4] = {1.0, M2 / M3, M1 / M3 - 6.0 * M2 * M2 / (M3 * M3),
                          -M1 * M2 / (M3 * M3) + 4.0 * M2 * M2 * M2 / (M3 * M3 * M3)};
    const double dB[4] = {0.0, M2 / (2.0 * M3), M1 / (2.0 * M3) + 1.5 * M2 * M2 / (M3 * M3),
                          -M1 * M2 / (2.0 * M3 * M3) - M2 * M2 * M2 / (M3 * M3 * M3)};
    double d2A[4][4] = {}, d2B[4][4] = {};
    d2A[1][2] = d2A[2][1] = 1.0 / M3;
    d2A[1][3] = d2A[3][1] = -M2 / (M3 * M3);
    d2A[2][2] = -12.0 * M2 / (M3 * M3);
    d2A[2][3] = d2A[3][2] = -M1 / (M3 * M3) + 12.0 * M2 * M2 / (M3 * M3 * M3);
    d2A[3][3] = 2.0 * M1 * M2 / (M3 * M3 * M3) - 12.0 * M2 * M2 * M2 / (M3 * M3 * M3 * M3);
    d2B[1][2] = d2B[2][1] = 1.0 / (2.0 * M3);
    d2B[1][3] = d2B[3][1] = -M2 / (2.0 * M3 * M3);
    d2B[2][2] = 3.0 * M2 / (M3 * M3);
    d2B[2][3] = d2B[3][2] = -M1 / (2.0 * M3 * M3) - 3.0 * M2 * M2 / (M3 * M3 * M3);
    d2B[3][3] = M1 * M2 / (M3 * M3 * M3) + 3.0 * M2 * M2 * M2 / (M3 * M3 * M3 * M3);

    const double c3 = pi / 6.0;  // d eps / d xi_3
    const double L = -std::log1p(-eps), L1 = 1.0 / (1.0 - eps), L2 = L1 * L1;
    const double As1 = 4.0 * g0, As2 = 4.0 * dg0;
    FreeEnergy f{};
    f.Phi = A * L + B * As;
    for (int k = 0; k < 4; ++k) f.dPhi[k] = dA[k] * L + dB[k] * As;
    f.dPhi[3] += c3 * (A * L1 + B * As1);
    for (int k = 0; k < 4; ++k)
        for (int l = 0; l < 4; ++l) f.d2Phi[k][l] = d2A[k][l] * L + d2B[k][l] * As;
    for (int k = 0; k < 4; ++k) {
        const double v = c3 * (dA[k] * L1 + dB[k] * As1);
        f.d2Phi[k][3] += v;
        f.d2Phi[3][k] += v;
    }
    f.d2Phi[3][3] += c3 * c3 * (A * L2 + B * As2);
    return f;
}

}  // namespace

void multiFluidClosures(const MfmInput& in, MfmResult& out) {
    checkInput(in);
    const int N = in.numberOfSpecies;
    const double th = in.granularTemperature;
    const MfmOptions& opt = in.options;
    resizeResult(N, out);

    // ---- 1. state (§2): n_i, m_i, xi_k; dropped species count as n_i = 0
    double n[maxSpecies], m[maxSpecies], sig[maxSpecies], xi[4] = {0.0, 0.0, 0.0, 0.0};
    int act[maxSpecies];
    int Na = 0;
    double ntot = 0.0, eps = 0.0, mass = 0.0;
    for (int i = 0; i < N; ++i) {
        sig[i] = in.diameter[i];
        const double v = sphereVolume(sig[i]);
        m[i] = in.density[i] * v;
        const bool kept = in.solidsFraction[i] >= droppedSpeciesFraction;
        n[i] = kept ? in.solidsFraction[i] / v : 0.0;
        if (kept) {
            act[Na++] = i;
            eps += in.solidsFraction[i];
            mass += in.solidsFraction[i] * in.density[i];
        }
        ntot += n[i];
        double sk = 1.0;
        for (int k = 0; k < 4; ++k, sk *= sig[i]) xi[k] += n[i] * sk;
        out.particleMass[i] = m[i];
        out.numberDensity[i] = n[i];
    }
    out.activeSpecies = Na;
    out.totalNumberDensity = ntot;
    out.solidsFraction = eps;
    out.hasMixtureDiffusion = opt.mixtureDiffusion;

    const auto& rdf = in.radialDistribution;
    const double g0 = rdf.g0(eps, in.maxPacking);
    const double dg0 = rdf.dg0(eps, in.maxPacking);
    const double As = rdf.reducedExcessFreeEnergy(eps, in.maxPacking);
    out.radialDistribution = g0;
    out.radialDistributionDerivative = dg0;
    out.reducedExcessFreeEnergy = As;

    if (Na == 0) {  // empty cell: ideal, no collisions
        out.contactValue.setConstant(g0);
        out.speciesTemperature.setConstant(th);
        out.thermodynamicForceMatrix = th * SpeciesMatrix::Identity(N, N);
        return;
    }

    // ---- pair quantities (§2): g_ij (4.1), M_ij, eta_ij, s_ij, kappa_ij
    const double dilute = 1.0 / (1.0 - eps);
    const double r23 = xi[2] / xi[3];  // 1 / Sauter mean diameter
    SpeciesMatrix M(N, N), eta(N, N), s(N, N), kap(N, N), sig3g(N, N), sigij(N, N);
    for (int i = 0; i < N; ++i) {
        for (int j = 0; j < N; ++j) {
            const double sij = 0.5 * (sig[i] + sig[j]);
            const double muij = m[i] * m[j] / (m[i] + m[j]);
            const double gij = dilute + (g0 - dilute) * sig[i] * sig[j] / sij * r23;
            sigij(i, j) = sij;
            out.contactValue(i, j) = gij;
            M(i, j) = m[i] / (m[i] + m[j]);
            eta(i, j) = 0.5 * (1.0 + in.restitution[i][j]);
            s(i, j) = std::sqrt(2.0 * pi * muij * th);
            kap(i, j) = eta(i, j) * gij * n[i] * n[j] * sij * sij;
            sig3g(i, j) = sij * sij * sij * gij;
        }
    }

    // ---- 2. closures without a linear solve (§4.2, §5, §7 factors)
    double pcOverTheta = 0.0, w = 0.0, wOverMass = 0.0, gam0 = 0.0, gam1 = 0.0;
    SpeciesVector sumJ(N), wRow(N);  // sum_j M_ji c3_ij and sum_j w_ij
    for (int i = 0; i < N; ++i) {
        double SJ = 0.0, SI = 0.0, SK = 0.0, wi = 0.0;
        for (int j = 0; j < N; ++j) {
            const double c3 = eta(i, j) * n[j] * sig3g(i, j);  // eta_ij n_j sigma_ij^3 g_ij
            SJ += M(j, i) * c3;
            SI += M(i, j) * c3;
            SK += M(i, j) * M(j, i) * c3;
            pcOverTheta += n[i] * c3;
            const double wij = eta(i, j) * s(i, j) * n[i] * n[j] * sigij(i, j) * sig3g(i, j);  // ... sigma^4 g
            wi += wij;
            wOverMass += wij / (m[i] + m[j]);
            const double loss = (1.0 - in.restitution[i][j] * in.restitution[i][j]) * n[i] * n[j] * sig3g(i, j) * th;
            gam0 += loss * (4.0 / sigij(i, j)) * std::sqrt(th * (m[i] + m[j]) / (2.0 * pi * m[i] * m[j]));
            gam1 += loss;
        }
        sumJ[i] = SJ;
        wRow[i] = wi;
        w += wi;
        out.partialPressure[i] = n[i] * th * (1.0 + (4.0 * pi / 3.0) * SJ);      // (4.3)
        out.shearFactor[i] = 1.0 + (8.0 * pi / 15.0) * SJ;                       // K^mu (7.1)
        out.conductionFactor[i] = 1.0 + (8.0 * pi / 5.0) * SK;                   // K^kappa (7.3)
        out.thermalFactor[i] = 1.0 + (4.0 * pi / 3.0) * SI;                      // K^T (4.6)
        out.dufourFactor[i] = 1.0 + (8.0 * pi / 15.0) * SI;                      // K^D (7.6)
    }
    pcOverTheta *= 2.0 * pi / 3.0;
    out.pressure = ntot * th + pcOverTheta * th;  // (4.2)
    out.collisionalShearViscosity = (4.0 / 15.0) * w;
    out.collisionalBulkViscosity = (4.0 / 9.0) * w;
    out.collisionalConductivity = (4.0 / 3.0) * wOverMass;
    out.dissipationRate = 0.5 * pi * gam0;
    out.dissipationDivergenceCoefficient = 0.5 * pi * gam1;
    out.dissipation = out.dissipationRate - out.dissipationDivergenceCoefficient * in.velocityDivergence;

    // ---- 3. b-system (7.1), SPD, on the kept species
    {
        SpeciesMatrix Lb = SpeciesMatrix::Zero(Na, Na);
        SpeciesVector rhs(Na);
        for (int I = 0; I < Na; ++I) {
            const int i = act[I];
            double diag = -(8.0 / 15.0) * kap(i, i) * s(i, i);
            for (int K = 0; K < Na; ++K) {
                const int k = act[K];
                diag += (8.0 / 15.0) * kap(i, k) * s(i, k) * (5.0 * M(i, k) + 3.0 * M(k, i));
                if (K != I) Lb(I, K) = -(16.0 / 15.0) * kap(i, k) * s(i, k) / (m[i] + m[k]);
            }
            Lb(I, I) = diag / m[i];
            rhs[I] = n[i] * out.shearFactor[i];
        }
        Eigen::LLT<SpeciesMatrix> llt(Lb);
        if (llt.info() != Eigen::Success) throwNotPositiveDefinite("shear-viscosity b-system (7.1)");
        const SpeciesVector b = llt.solve(rhs);
        double muKin = 0.0;
        for (int I = 0; I < Na; ++I) {
            const int i = act[I];
            out.shearCoefficient[i] = b[I];
            out.kineticViscosity[i] = 0.5 * n[i] * th * b[I];
            muKin += out.kineticViscosity[i] * out.shearFactor[i];
        }
        out.kineticShearViscosity = opt.viscositySonineFactor * muKin;
        out.shearViscosity = out.kineticShearViscosity + out.collisionalShearViscosity;  // (8.1)
        for (int i = 0; i < N; ++i)  // (8.4)
            out.partialShearViscosity[i] =
                opt.viscositySonineFactor * out.kineticViscosity[i] * out.shearFactor[i] + (4.0 / 15.0) * wRow[i];
    }

    // ---- 4. h-system (7.2): (-L + c n n^T) h = -n o Delta, SPD
    {
        for (int i = 0; i < N; ++i) {
            for (int j = 0; j < N; ++j) out.energyExchange(i, j) = 8.0 * kap(i, j) * s(i, j) / (m[i] + m[j]);
            out.compressionWorkExcess[i] = (4.0 * pi / 3.0) * sumJ[i] - pcOverTheta / ntot;
        }
        const SpeciesMatrix& Q = out.energyExchange;
        if (Na >= 2) {
            SpeciesMatrix A = SpeciesMatrix::Zero(Na, Na);
            SpeciesVector nv(Na), rhs(Na);
            for (int I = 0; I < Na; ++I) {
                const int i = act[I];
                nv[I] = n[i];
                rhs[I] = -n[i] * out.compressionWorkExcess[i];
                for (int K = 0; K < Na; ++K) {
                    if (K == I) continue;
                    const int k = act[K];
                    A(I, K) = -Q(i, k);
                    A(I, I) += Q(i, k);
                }
            }
            const double c = A.trace() / (Na * nv.squaredNorm());
            A.noalias() += c * nv * nv.transpose();
            Eigen::LLT<SpeciesMatrix> llt(A);
            if (llt.info() != Eigen::Success) throwNotPositiveDefinite("species-temperature h-system (7.2)");
            const SpeciesVector h = llt.solve(rhs);
            for (int I = 0; I < Na; ++I) out.temperatureCoefficient[act[I]] = h[I];
        }
        const SpeciesVector& h = out.temperatureCoefficient;
        double lamH = 0.0;
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j) lamH += Q(i, j) * (h[i] - h[j]) * (h[i] - h[j]);
        out.nonEquipartitionBulkViscosity = 0.5 * th * lamH;
        out.bulkViscosity = out.collisionalBulkViscosity + out.nonEquipartitionBulkViscosity;
        for (int i = 0; i < N; ++i) {  // (8.4)
            out.partialBulkViscosity[i] =
                (4.0 / 9.0) * wRow[i] - (4.0 * pi / 3.0) * th * h[i] * n[i] * sumJ[i];
            double ratio = 1.0;
            if (eps > speciesTemperatureMinSolids) {
                ratio = 1.0 + h[i] * in.velocityDivergence;
                if (ratio < speciesTemperatureMinRatio || ratio > speciesTemperatureMaxRatio) {
                    ratio = ratio < speciesTemperatureMinRatio ? speciesTemperatureMinRatio : speciesTemperatureMaxRatio;
                    ++out.clippedSpeciesTemperatures;
                }
            }
            out.speciesTemperature[i] = th * ratio;
        }
    }

    // ---- 5. vector system (7.4): B00, B01 and A = -diag(m/theta) B11 (SPD); B10 = diag(theta/m) B01^T.
    //      K~ = -B00 + B01 B11^-1 B10 = -B00 - B01 A^-1 B01^T;   alpha_T = B11^-1 r = -A^-1 rho,
    //      rho_i = (5/2) n_i theta K^kappa_i;  t = B01 alpha_T;  ell = (5/2) theta n K^D - t (7.6).
    {
        SpeciesMatrix B00 = SpeciesMatrix::Zero(Na, Na), B01 = SpeciesMatrix::Zero(Na, Na),
                      A = SpeciesMatrix::Zero(Na, Na);
        SpeciesVector rho(Na);
        for (int I = 0; I < Na; ++I) {
            const int i = act[I];
            rho[I] = 2.5 * n[i] * th * out.conductionFactor[i];
            for (int K = 0; K < Na; ++K) {
                const int k = act[K];
                const double Mi = M(i, k), Mk = M(k, i), kp = kap(i, k) * s(i, k);
                B00(I, I) -= (8.0 / 3.0) * kp;
                B00(I, K) += (8.0 / 3.0) * kp;
                B01(I, I) -= (4.0 / 3.0) * kp * Mk;
                B01(I, K) += (4.0 / 3.0) * kp * Mi;
                A(I, I) += (2.0 / 3.0) * kp * (30.0 * Mi * Mi + 16.0 * Mi * Mk + 13.0 * Mk * Mk);
                A(I, K) -= 18.0 * kp * Mi * Mk;
            }
        }
        Eigen::LLT<SpeciesMatrix> llt(A);
        if (llt.info() != Eigen::Success) throwNotPositiveDefinite("heat-flux block B11 of the vector system (7.4)");
        const SpeciesVector z = llt.solve(rho);  // -alpha_T
        out.kineticConductivity = opt.conductivitySonineFactor * rho.dot(z) / th;
        out.conductivity = out.collisionalConductivity + out.kineticConductivity;
        const SpeciesVector tSchur = -(B01 * z);

        SpeciesMatrix Kt = -B00;
        if (opt.sonineDiffusion == 2) {
            SpeciesMatrix W = B01.transpose();
            llt.matrixL().solveInPlace(W);  // W = L^-1 B01^T, B01 A^-1 B01^T = W^T W
            Kt.noalias() -= W.transpose() * W;
        }
        for (int I = 0; I < Na; ++I) {
            const int i = act[I];
            out.dufourCoefficient[i] = 2.5 * th * n[i] * out.dufourFactor[i] - tSchur[I];
            out.thermalForce[i] = opt.sonineDiffusion == 2 ? tSchur[I] : 0.0;
            for (int K = 0; K < Na; ++K) {
                const int k = act[K];
                out.frictionOperator(i, k) = Kt(I, K);
                if (K != I) {
                    out.friction(i, k) = -Kt(I, K);
                    out.frictionFirstApproximation(i, k) = (8.0 / 3.0) * kap(i, k) * s(i, k);
                }
            }
        }

        // ---- mixture formulation (7.5): bordered [[K~, c w], [c w^T, 0]], w_i = mass fractions
        if (opt.mixtureDiffusion && Na >= 2) {
            BorderedMatrix Mb = BorderedMatrix::Zero(Na + 1, Na + 1);
            Mb.topLeftCorner(Na, Na) = Kt;
            const double scale = Kt.trace() / Na;  // leaves the top-left block of the inverse unchanged
            for (int I = 0; I < Na; ++I) {
                const int i = act[I];
                const double wi = in.solidsFraction[i] * in.density[i] / mass;
                Mb(I, Na) = Mb(Na, I) = scale * wi;
            }
            Eigen::PartialPivLU<BorderedMatrix> lu(Mb);
            const BorderedMatrix inv = lu.inverse();
            for (int I = 0; I < Na; ++I) {
                const int i = act[I];
                double dt = 0.0, dtFull = 0.0;
                for (int K = 0; K < Na; ++K) {
                    const int k = act[K];
                    out.diffusion(i, k) = ntot * th * inv(I, K);
                    dt -= inv(I, K) * out.thermalForce[k];
                }
                out.thermalDiffusion[i] = dt;
                for (int K = 0; K < Na; ++K) {
                    const int k = act[K];
                    const double wk = in.solidsFraction[k] * in.density[k] / mass;
                    dtFull += out.diffusion(i, k) * (n[k] * out.thermalFactor[k] - wk * out.pressure / th) / ntot;
                }
                out.thermalDiffusionFull[i] = dt + dtFull;
            }
        }
    }

    // ---- 6. chemical potential (4.4)-(4.5) and thermodynamic force matrix (4.6)
    {
        const FreeEnergy f = freeEnergy(xi, eps, As, g0, dg0);
        out.excessFreeEnergy = f.Phi * th;
        double etaBar = 0.0;
        for (int i = 0; i < N; ++i)
            for (int j = 0; j < N; ++j) etaBar += n[i] * n[j] * eta(i, j);
        etaBar /= ntot * ntot;
        out.chemicalPotentialRestitution = etaBar;
        for (int i = 0; i < N; ++i) {
            const double pi_[4] = {1.0, sig[i], sig[i] * sig[i], sig[i] * sig[i] * sig[i]};
            double mu = 0.0;
            for (int k = 0; k < 4; ++k) mu += f.dPhi[k] * pi_[k];
            out.excessChemicalPotential[i] = mu;
            for (int j = 0; j < N; ++j) {
                const double pj[4] = {1.0, sig[j], sig[j] * sig[j], sig[j] * sig[j] * sig[j]};
                double H = 0.0;
                for (int k = 0; k < 4; ++k)
                    for (int l = 0; l < 4; ++l) H += pi_[k] * f.d2Phi[k][l] * pj[l];
                out.chemicalPotentialHessian(i, j) = H;
                out.thermodynamicForceMatrix(i, j) = th * ((i == j ? 1.0 : 0.0) + etaBar * n[i] * H);
            }
        }
    }

    requireFinite(where, "p_s", out.pressure);
    requireFinite(where, "mu_s", out.shearViscosity);
    requireFinite(where, "lambda_s", out.bulkViscosity);
    requireFinite(where, "kappa_s", out.conductivity);
    requireFinite(where, "gamma0", out.dissipationRate);
    requireFinite(where, "F_ex", out.excessFreeEnergy);
}

}  // namespace denseBed::closures::multiFluid
