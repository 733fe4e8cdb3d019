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
//
// integration exponential (default): the velocity relaxes exactly over each step towards
// v_inf = u_g + F_other/K (docs/liggghts/fix-drag-dense.md), stable for any K dt/m; the fix must then be
// the last fix with post_force. integration explicit: the plain K (u_g - v) force.
//
// Stored for the coupling (this step, local atoms): the drag force the gas must get back, excluding
// -V_p grad p (dragForce(), extract("dragForce"), per-atom output f_ID[1..3]) and K (dragCoefficient(),
// extract("dragCoefficient")). Global vector (3): the total drag force on the group.
//
// Coupled runs (denseDemFoam): atomGasField() switches the fix to per-atom gas values (u_g, grad p, eps_g,
// <d>) that the coupling fills for the local atoms before each sub-cycle. They are atom properties: they
// move with their atom when LIGGGHTS sorts the atoms or migrates them to another rank inside the
// sub-cycle (copy_arrays, pack_exchange / unpack_exchange), so a parallel run needs no re-send.
#include "denseBed/cfdDem/GasFieldProvider.h"
#include "denseBed/closures/drag/DragLaws.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixDragDense : public Fix {
public:
    enum class Integration { exponential, explicit_ };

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

    // The per-atom gas values of the local atoms, to be filled now ([nlocal][3] packed vectors, [nlocal]
    // scalars); serves them to the drag from the next run on (with gasDensity/gasViscosity of the
    // keywords), and the local Sauter mean only if `sauter`. The pointers are valid until the next run.
    // An atom created or deleted before the next fill is an error of the next force evaluation.
    struct AtomGas {
        double* velocity;
        double* pressureGradient;
        double* voidFraction;
        double* sauterDiameter;
    };
    AtomGas atomGasField(bool sauter);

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

private:
    void applyDrag(double dt);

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
    denseBed::cfdDem::UniformGasField uniform_;
    denseBed::cfdDem::GasFieldProvider* provider_ = &uniform_;

    double** dragForce_ = nullptr;      // [nmax][3]
    double* dragCoefficient_ = nullptr;  // [nmax]
    double** gasVelocity_ = nullptr;     // [nmax][3] per-atom gas values (coupled runs)
    double** gasPressureGradient_ = nullptr;
    double* gasVoidFraction_ = nullptr;  // NaN: not filled
    double* gasSauter_ = nullptr;
    int capacity_ = 0;
    AtomGasProvider atomGas_{*this};
    bool atomSauter_ = false;
    double filledAtoms_ = -1.0;  // atom->natoms at the last fill

    double localTotal_[3] = {0.0, 0.0, 0.0};
    double globalTotal_[3] = {0.0, 0.0, 0.0};
    long evaluations_ = 0, reducedAt_ = -1;  // force evaluations so far; the one last reduced
};

}  // namespace LAMMPS_NS
