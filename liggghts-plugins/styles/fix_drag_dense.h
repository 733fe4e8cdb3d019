#pragma once
// fix drag/dense: the gas-particle force of the thesis CFD-DEM (models.md §2.2, §2.3, Eq. 2.5) on each
// particle of the group, with the drag law chosen by name from the closures library (§2.8):
//
//   F_a = K_a (u_g - v_a) - V_a grad p,   K_a = 3 pi mu_g d_a eps_g F(phi, Re, y_a)   [kg/s]
//
// with eps_g, u_g, grad p, the local species fraction and the local Sauter mean taken per particle from
// a denseBed::cfdDem::GasFieldProvider (uniform from the keywords, or set by the coupling layer).
//
//   fix ID group drag/dense model <law> [gasVelocity ux uy uz] [voidFraction e] [pressureGradient gx gy gz]
//       [gasDensity r] [gasViscosity m] [sauterDiameter d] [integration exponential|explicit]
//       [exchange semiImplicit|conservative]
//
// integration exponential (default): the velocity relaxes exactly over each step towards
// v_inf = u_g + F_other/K (docs/liggghts/fix-drag-dense.md), stable for any K dt/m; the fix must then be
// the last fix with post_force. integration explicit: the plain K (u_g - v) force.
//
// Stored for the coupling (this step, local atoms): the drag force the gas must get back, excluding
// -V_p grad p (dragForce(), extract("dragForce"), per-atom output f_ID[1..3]) and K (dragCoefficient(),
// extract("dragCoefficient")). Global vector (3): the total drag force on the group.
//
// exchange conservative (docs/cfd-dem.md, "Momentum exchange"): each run (one flow step's
// sub-cycle) gives particle a the constant drag F_a = K_a (u_g,a - v_a), with K_a and v_a as they are at the
// start of the run (those the coupling mapped to the gas: Ksl = sum w K / V, Us = sum w K v / sum w K) and
// u_g,a this run's gas values: sum_a F_a dt_run is then the gas's implicit drag impulse of the last flow
// step, to round-off. The frozen force is explicit over the run; a particle with K dt_run / m >= 1, or every
// particle when no K was evaluated (or restored from a restart) for the current particles, gets the
// semiImplicit update of `integration` for that run. K is still evaluated every step (for the next map).
// exchange semiImplicit (default): the drag of `integration` from the current K and v every step.
// Either way dragImpulse() is the drag impulse the particles received over the last run, sum of drag times
// the kick each force evaluation drives (velocity Verlet: dt/2 at setup and at the last step, dt between).
// K is written to restart files (per-atom restart data), so a resumed run freezes what the uninterrupted
// one froze.
//
// Coupled runs (denseDemFoam): atomGasField() switches the fix to per-atom gas values (u_g, grad p, eps_g,
// <d>, and rho_g for a compressible gas) that the coupling fills for the local atoms before each sub-cycle. They are atom properties: they
// move with their atom when LIGGGHTS sorts the atoms or migrates them to another rank inside the
// sub-cycle (copy_arrays, pack_exchange / unpack_exchange), so a parallel run needs no re-send; so does the
// frozen drag of exchange conservative.
#include "denseBed/cfdDem/GasFieldProvider.h"
#include "denseBed/closures/drag/DragLaws.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixDragDense : public Fix {
public:
    enum class Integration { exponential, explicit_ };
    enum class Exchange { semiImplicit, conservative };

    FixDragDense(LAMMPS* lmp, int narg, char** arg);
    ~FixDragDense() override;

    int setmask() override;
    void init() override;
    void setup(int vflag) override;
    void post_force(int vflag) override;
    double compute_vector(int n) override;
    void* extract(const char* name, int& dim) override;

    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    double memory_usage() override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int i) override;
    int maxsize_restart() override;

    // The per-atom gas values of the local atoms, to be filled now ([nlocal][3] packed vectors, [nlocal]
    // scalars); serves them to the drag from the next run on (with gasViscosity of the keywords), the
    // local Sauter mean only if `sauter`, and the local gas density only if `density` (otherwise
    // gasDensity of the keywords). The pointers are valid until the next run.
    // An atom created or deleted before the next fill is an error of the next force evaluation.
    struct AtomGas {
        double* velocity;
        double* pressureGradient;
        double* voidFraction;
        double* sauterDiameter;
        double* gasDensity;
    };
    AtomGas atomGasField(bool sauter, bool density = false);

    // The coupling layer's gas fields (not owned; it must outlive the fix or be reset). nullptr goes
    // back to the uniform field of the keywords.
    void setGasFieldProvider(denseBed::cfdDem::GasFieldProvider* provider);
    denseBed::cfdDem::GasFieldProvider& gasFieldProvider() { return *provider_; }
    denseBed::cfdDem::UniformGasField& uniformGasField() { return uniform_; }

    // Per local atom, from the last force evaluation (setup or post_force): the drag force on the
    // particle [N] whose reaction the gas gets (excluding -V_p grad p), and K [kg/s]
    // (beta_a = K (1 - eps_g) / V_a). Atoms outside the group have zeros.
    double** dragForce() const { return dragForce_; }
    const double* dragCoefficient() const { return dragCoefficient_; }
    const denseBed::closures::drag::DragLawEntry& law() const { return law_; }
    Integration integration() const { return integration_; }
    Exchange exchange() const { return exchange_; }

    // The drag impulse [N s] the particles received over the last run, summed over the ranks (collective).
    void dragImpulse(double out[3]);
    // exchange conservative, last run (collective): particles with a frozen drag, particles integrated
    // semiImplicit, whether that was for want of drag coefficients, and the largest K dt_run / m with its
    // particle (tag, K, m; tag -1 when there were no particles).
    struct ExchangeSummary {
        long frozen = 0, semiImplicit = 0;
        bool noCoefficients = false;
        double worstRatio = 0.0, worstK = 0.0, worstMass = 0.0, runTime = 0.0;
        int worstTag = -1;
    };
    ExchangeSummary exchangeSummary();

private:
    // h: the step of the exponential update; kick: the time the force drives the velocity (the impulse
    // weight); freeze: the set-up of a run, where exchange conservative fixes the drag of the run.
    void applyDrag(double h, double kick, bool freeze);
    bool coefficientsValid();

    class AtomGasProvider final : public denseBed::cfdDem::GasFieldProvider {
    public:
        explicit AtomGasProvider(FixDragDense& fix) : fix_(fix) {}
        denseBed::cfdDem::GasFieldView fields(const denseBed::cfdDem::ParticleView& particles) override;
        std::string describe() const override { return "coupled (per-atom values of the CFD mesh)"; }
    private:
        FixDragDense& fix_;
        double gasDensity_ = 0.0, gasViscosity_ = 0.0;
    };
    friend class AtomGasProvider;

    denseBed::closures::drag::DragLawEntry law_{};
    Integration integration_ = Integration::exponential;
    Exchange exchange_ = Exchange::semiImplicit;
    denseBed::cfdDem::UniformGasField uniform_;
    denseBed::cfdDem::GasFieldProvider* provider_ = &uniform_;

    double** dragForce_ = nullptr;      // [nmax][3]
    double* dragCoefficient_ = nullptr;  // [nmax]
    double** gasVelocity_ = nullptr;     // [nmax][3] per-atom gas values (coupled runs)
    double** gasPressureGradient_ = nullptr;
    double* gasVoidFraction_ = nullptr;  // NaN: not filled
    double* gasSauter_ = nullptr;
    double* gasDensityAtom_ = nullptr;   // rho_g at the atom (compressible gas)
    double** frozenDrag_ = nullptr;      // [nmax][4]: frozen drag of this run [N], 1 frozen / 0 semiImplicit
    int capacity_ = 0;
    AtomGasProvider atomGas_{*this};
    bool atomSauter_ = false, atomDensity_ = false;
    double filledAtoms_ = -1.0;  // atom->natoms at the last fill

    double localTotal_[3] = {0.0, 0.0, 0.0};
    double globalTotal_[3] = {0.0, 0.0, 0.0};
    long evaluations_ = 0, reducedAt_ = -1;  // force evaluations so far; the one last reduced
    double natomsEvaluated_ = -1.0;          // atom->natoms at the last force evaluation
    long restoredAtoms_ = 0;                 // local atoms whose K came from a restart file

    double impulse_[3] = {0.0, 0.0, 0.0};   // local drag impulse of this run [N s]
    ExchangeSummary local_;                  // this rank's part (worst: its own particles)
};

}  // namespace LAMMPS_NS
