#pragma once
// What the DEM side reads of the gas, per particle: the OpenFOAM- and LIGGGHTS-free interface between
// the drag fix (fix drag/dense) and whoever knows the gas field (models.md §2.2, §2.3, §2.7).
//
//   * the coupled solver (issue 4) interpolates u_g, eps_g, grad p, the local species fraction and the
//     local Sauter mean from the CFD mesh to the particles every coupling step and hands them over as
//     per-particle arrays (PerParticleGasField, or its own provider backed by LIGGGHTS per-atom storage);
//   * DEM-only studies and tests use constant values (UniformGasField).
//
// Access is batched: once per DEM step the drag fix asks the provider for a GasFieldView of the current
// local particles and then reads plain strided arrays, with no virtual call per particle. A uniform field
// is a stride-0 view of a few numbers, so it costs no per-particle storage. Nothing here allocates per
// step: PerParticleGasField grows its arrays only when the particle count exceeds the capacity.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "denseBed/closures/core/ClosureError.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::cfdDem {

// The local particles of one DEM rank, in the DEM's local index order (LIGGGHTS atom->x etc.).
// A provider may use positions (a prescribed field u_g(x)), tags (its own storage keyed by particle id)
// or only the count (arrays filled in local order).
struct ParticleView {
    std::size_t count = 0;                   // local particles 0 .. count-1
    const double* const* position = nullptr;  // [count][3] particle centres [m]
    const double* radius = nullptr;           // [count] [m]
    const int* tag = nullptr;                 // [count] global particle ids
    const int* type = nullptr;                // [count] particle (species) types, 1-based
    long step = 0;                            // DEM time step number
    double time = 0.0;                        // simulated time [s]
};

// A per-particle scalar: value of particle i = data[i * stride]. stride 0 = one value for all;
// data == nullptr = "not known" (only allowed for the optional fields below).
struct ScalarField {
    const double* data = nullptr;
    std::size_t stride = 0;

    bool known() const { return data != nullptr; }
    double operator[](std::size_t i) const { return data[i * stride]; }
};

// A per-particle 3-vector: components of particle i at data + i * stride (stride 3 for packed
// [n][3] arrays, 0 for one vector for all).
struct VectorField {
    const double* data = nullptr;
    std::size_t stride = 0;

    bool known() const { return data != nullptr; }
    const double* operator[](std::size_t i) const { return data + i * stride; }
};

// The gas seen by each local particle, valid until the next call of GasFieldProvider::fields().
struct GasFieldView {
    VectorField velocity;          // u_g at the particle [m/s] (required)
    ScalarField voidFraction;      // eps_g at the particle, in (0, 1] [-] (required)
    VectorField pressureGradient;  // grad p at the particle [Pa/m] (required; zeros for none)
    // Local solids fraction eps_i of the particle's own species [-], in [0, 1 - eps_g]; unknown
    // (nullptr) means a single species, eps_i = 1 - eps_g (optional).
    ScalarField speciesSolidsFraction;
    // Local Sauter mean <d> of the solids [m] (thesis Eq. 5.4); unknown or a value 0 means "use the
    // particle's own diameter" (a cell with one species) (optional).
    ScalarField sauterDiameter;
    ScalarField gasDensity;    // rho_g [kg/m^3] (required)
    ScalarField gasViscosity;  // mu_g [Pa s] (required)
};

// Source of the gas fields for the drag fix. fields() is called once per DEM step (and once in each run's
// set-up) with the current local particles; it may refresh internal arrays but must not allocate unless
// the particle count grew. It throws denseBed::ClosureError when it cannot serve these particles.
class GasFieldProvider {
public:
    virtual ~GasFieldProvider() = default;
    virtual GasFieldView fields(const ParticleView& particles) = 0;
    // For messages: "uniform", "coupled (CFD mesh)", ...
    virtual std::string describe() const = 0;
};

// Checks shared by the providers: the values the drag laws cannot take are errors, not NaN.
inline void checkGasValues(const char* where, double voidFraction, double gasDensity, double gasViscosity) {
    if (!(voidFraction > 0.0 && voidFraction <= 1.0))
        closures::throwOutOfRange(where, "voidFraction", voidFraction, "(0, 1]");
    closures::requirePositive(where, "gasDensity", gasDensity);
    closures::requirePositive(where, "gasViscosity", gasViscosity);
}

// Constant gas state everywhere (DEM-only studies, tests): a stride-0 view, no per-particle storage.
// Defaults: gas at rest, eps_g = 1, no pressure gradient, air of the thesis (models.md §2.1).
class UniformGasField final : public GasFieldProvider {
public:
    UniformGasField() = default;

    void setVelocity(double ux, double uy, double uz) { velocity_[0] = ux, velocity_[1] = uy, velocity_[2] = uz; }
    void setPressureGradient(double gx, double gy, double gz) {
        pressureGradient_[0] = gx, pressureGradient_[1] = gy, pressureGradient_[2] = gz;
    }
    void setVoidFraction(double e) {
        checkGasValues("UniformGasField", e, gasDensity_, gasViscosity_);
        voidFraction_ = e;
    }
    void setGasDensity(double rho) {
        closures::requirePositive("UniformGasField", "gasDensity", rho);
        gasDensity_ = rho;
    }
    void setGasViscosity(double mu) {
        closures::requirePositive("UniformGasField", "gasViscosity", mu);
        gasViscosity_ = mu;
    }
    // <d> of the mixture [m]; 0 = every particle uses its own diameter (one species).
    void setSauterDiameter(double d) {
        closures::requireNonNegative("UniformGasField", "sauterDiameter", d);
        sauterDiameter_ = d;
    }

    const double* velocity() const { return velocity_; }
    const double* pressureGradient() const { return pressureGradient_; }
    double voidFraction() const { return voidFraction_; }
    double gasDensity() const { return gasDensity_; }
    double gasViscosity() const { return gasViscosity_; }
    double sauterDiameter() const { return sauterDiameter_; }

    GasFieldView fields(const ParticleView&) override {
        GasFieldView v;
        v.velocity = {velocity_, 0};
        v.voidFraction = {&voidFraction_, 0};
        v.pressureGradient = {pressureGradient_, 0};
        v.sauterDiameter = {&sauterDiameter_, 0};
        v.gasDensity = {&gasDensity_, 0};
        v.gasViscosity = {&gasViscosity_, 0};
        return v;  // speciesSolidsFraction unknown: one species
    }
    std::string describe() const override { return "uniform"; }

private:
    double velocity_[3] = {0.0, 0.0, 0.0};
    double pressureGradient_[3] = {0.0, 0.0, 0.0};
    double voidFraction_ = 1.0;
    double gasDensity_ = closures::airDensity;
    double gasViscosity_ = closures::airViscosity;
    double sauterDiameter_ = 0.0;
};

// Per-particle arrays in the DEM's local index order, filled by the coupling layer after it has
// interpolated the CFD fields to the particles (issue 4). The arrays are valid for the particle order at
// fill time: the coupling refills them after every exchange/sort of the DEM particles (or keeps its own
// provider backed by migrating per-atom storage). fields() throws if the particle count changed since
// the last resize(). Optional fields are served only when enabled.
class PerParticleGasField final : public GasFieldProvider {
public:
    // Sets the number of particles; grows the storage only when n exceeds the capacity.
    void resize(std::size_t n) {
        count_ = n;
        if (n > capacity_) {
            capacity_ = n + n / 4 + 16;
            velocity_.resize(3 * capacity_);
            pressureGradient_.resize(3 * capacity_);
            voidFraction_.resize(capacity_);
            gasDensity_.resize(capacity_);
            gasViscosity_.resize(capacity_);
            speciesSolidsFraction_.resize(capacity_);
            sauterDiameter_.resize(capacity_);
        }
    }
    std::size_t size() const { return count_; }

    // Writable arrays for the coupling layer: [n][3] packed vectors and [n] scalars.
    double* velocity() { return velocity_.data(); }
    double* pressureGradient() { return pressureGradient_.data(); }
    double* voidFraction() { return voidFraction_.data(); }
    double* gasDensity() { return gasDensity_.data(); }
    double* gasViscosity() { return gasViscosity_.data(); }
    double* speciesSolidsFraction() { return speciesSolidsFraction_.data(); }
    double* sauterDiameter() { return sauterDiameter_.data(); }

    // Whether fields() serves the optional arrays (default: not known).
    void enableSpeciesSolidsFraction(bool on) { hasSpecies_ = on; }
    void enableSauterDiameter(bool on) { hasSauter_ = on; }

    // The particle ids of the filled arrays, in their order. With them, fields() follows the particles
    // when the DEM reorders them after the fill (atom sorting and exchange at a neighbour-list rebuild
    // inside the sub-cycle, a restart): it serves the values of particle `tag` wherever it now sits.
    void setTags(const int* tags) {
        tags_.assign(tags, tags + count_);
        int maxTag = 0;
        for (int t : tags_) maxTag = std::max(maxTag, t);
        if (static_cast<std::size_t>(maxTag) + 1 > slotOfTag_.size()) slotOfTag_.resize(maxTag + 1 + maxTag / 4, -1);
        for (std::size_t i = 0; i < count_; ++i) slotOfTag_[tags_[i]] = static_cast<int>(i);
    }

    GasFieldView fields(const ParticleView& particles) override {
        if (particles.count != count_)
            throw ClosureError("PerParticleGasField: filled for " + std::to_string(count_) +
                               " particles, asked for " + std::to_string(particles.count) +
                               " (refill after the DEM particles change)");
        const std::size_t n = count_;
        bool sameOrder = tags_.empty() || particles.tag == nullptr;
        if (!sameOrder) {
            sameOrder = true;
            for (std::size_t i = 0; i < n && sameOrder; ++i) sameOrder = particles.tag[i] == tags_[i];
        }
        if (sameOrder) return view(velocity_.data(), pressureGradient_.data(), voidFraction_.data(),
                                   gasDensity_.data(), gasViscosity_.data(), speciesSolidsFraction_.data(),
                                   sauterDiameter_.data());
        // Reordered: gather each particle's values by id into scratch arrays (no allocation once grown).
        const std::size_t c = std::max<std::size_t>(capacity_, 1);
        reorder_.resize(11 * c);
        double* u = reorder_.data();
        double* g = u + 3 * c;
        double* e = g + 3 * c;
        double* density = e + c;
        double* viscosity = density + c;
        double* species = viscosity + c;
        double* sauter = species + c;
        for (std::size_t i = 0; i < n; ++i) {
            const int tag = particles.tag[i];
            const int j = (tag >= 0 && static_cast<std::size_t>(tag) < slotOfTag_.size()) ? slotOfTag_[tag] : -1;
            if (j < 0 || static_cast<std::size_t>(j) >= n || tags_[j] != tag)
                throw ClosureError("PerParticleGasField: particle id " + std::to_string(tag) +
                                   " was not filled (refill after the DEM particles change)");
            for (int d = 0; d < 3; ++d) {
                u[3 * i + d] = velocity_[3 * j + d];
                g[3 * i + d] = pressureGradient_[3 * j + d];
            }
            e[i] = voidFraction_[j];
            density[i] = gasDensity_[j];
            viscosity[i] = gasViscosity_[j];
            species[i] = speciesSolidsFraction_[j];
            sauter[i] = sauterDiameter_[j];
        }
        return view(u, g, e, density, viscosity, species, sauter);
    }
    std::string describe() const override { return "per-particle arrays"; }

private:
    GasFieldView view(const double* u, const double* g, const double* e, const double* rho, const double* mu,
                      const double* species, const double* sauter) const {
        GasFieldView v;
        v.velocity = {u, 3};
        v.voidFraction = {e, 1};
        v.pressureGradient = {g, 3};
        v.gasDensity = {rho, 1};
        v.gasViscosity = {mu, 1};
        if (hasSpecies_) v.speciesSolidsFraction = {species, 1};
        if (hasSauter_) v.sauterDiameter = {sauter, 1};
        return v;
    }

    std::size_t count_ = 0, capacity_ = 0;
    bool hasSpecies_ = false, hasSauter_ = false;
    std::vector<int> tags_, slotOfTag_;
    std::vector<double> reorder_;
    std::vector<double> velocity_, pressureGradient_, voidFraction_, gasDensity_, gasViscosity_,
        speciesSolidsFraction_, sauterDiameter_;
};

}  // namespace denseBed::cfdDem
