/*---------------------------------------------------------------------------*\
    denseBed: the OpenFOAM side of the in-process CFD-DEM coupling.

Description
    Owns the LIGGGHTS instance (through denseBed::liggghts::DemBridge), the
    void-fraction kernel and the particle <-> cell map, all selected by name
    in constant/couplingProperties:

        liggghtsScript      "constant/liggghts/in.liggghts";  // relative to the case
        dragModel           ErgunWenYu;    // closures::drag::AllDragLaws
        voidFractionKernel  divided;       // centre | divided | diffused
        kernelBandwidth     1;             // sigma/d of "diffused"
        equationOfState     constant;      // constant | idealGas
        gasDensity          1.2;           // [kg/m3] (constant)
        molarMass           0.0289647;     // [kg/mol] (idealGas; default dry air)
        temperature         293.15;        // [K] (idealGas; isothermal)
        gasViscosity        1.8e-5;        // [Pa s]
        minVoidFraction     0.3;           // below it solids are moved to neighbours
        momentumExchange    conservative;  // conservative (default) | semiImplicit (docs/cfd-dem.md)
        demSetup            minimal;       // minimal (default) | full: LIGGGHTS set-up before each sub-cycle

    equationOfState idealGas (models.md §2.1, the thesis gas): rho_g = p M/(R T)
    with p the absolute pressure (0/p in Pa, e.g. 101325 at the outlet),
    isothermal; the gas equations are then those of a compressible gas and
    every particle's drag gets the density of its cells. constant: rho_g
    fixed, p may be a gauge pressure.

    The DEM sub-cycles deltaT/demTimestep steps per flow step (one source of
    truth: denseBed::cfdDem::CouplingClock; an error names both values if the
    ratio is not an integer).

    momentumExchange conservative: the particles of flow step n+1 get the
    constant drag K_p (sum_c w_pc U_c - v_p) with the K_p, v_p and weights
    that built Ksl and Us of flow step n, so that their drag impulse P over
    the sub-cycle equals the gas's implicit drag impulse
    G = sum_c Ksl_c (U_c - Us_c) V_c deltaT of step n to round-off (the
    gather is the transpose of the scatter). Logged every flow step with
    |P - G_prev|/|G_prev|; particles with K dt/m >= 1 fall back to the
    semi-implicit update, named in the log.

    Parallel runs (-parallel, docs/parallel.md): LIGGGHTS keeps its own spatial
    decomposition and OpenFOAM its decomposePar one. Each DEM rank sends each
    of its particles only to the gas ranks whose box of cells, inflated by
    the kernel's reach, touches it (denseBed::cfdDem::ParticleExchange); each
    gas rank keeps the kernel shares of its own cells, so every sub-volume is
    counted once; the cells -> particles sums go back the same way and are
    added on the particle's DEM rank. The gas mesh must then be a uniform
    Cartesian grid (its lattice makes every rank locate a point in the same
    cell). The overfull-cell limiter redistributes inside each processor's
    part of the mesh (never across a processor face).

\*---------------------------------------------------------------------------*/
#ifndef cfdDemCoupling_H
#define cfdDemCoupling_H

#include <memory>
#include <vector>

#include "denseBed/cfdDem/CouplingClock.h"
#include "denseBed/cfdDem/DistributedParticleMap.h"
#include "denseBed/cfdDem/ParticleCellMap.h"

#include "fvCFD.H"
#include "meshSearch.H"

namespace denseBed { namespace liggghts { class DemBridge; } }

namespace Foam
{

// The gas mesh as the OpenFOAM-free coupling core sees it. Cell search: O(1) arithmetic when the mesh is
// a uniform Cartesian grid (the block meshes of pseudo-2D beds, detected from the cell centres),
// otherwise OpenFOAM's walking search from the previous cell.
class foamMeshView : public denseBed::cfdDem::CellLocator
{
    const fvMesh& mesh_;
    meshSearch search_;
    bool cartesian_ = false;
    double lo_[3], h_[3];
    int n_[3];
    std::vector<int> cartesianToCell_;
    std::vector<double> centres_, volumes_;
    std::vector<int> offsets_, neighbours_;
    denseBed::cfdDem::MeshView view_;

    // Parallel runs: the global lattice and the global ijk of each own cell.
    bool globalLattice_ = false;
    denseBed::cfdDem::Lattice lattice_;
    std::vector<int> ownIjk_;

    void detectGlobalLattice();

public:
    explicit foamMeshView(const fvMesh& mesh);
    const denseBed::cfdDem::MeshView& view() const { return view_; }
    int findCell(const double point[3], int hint) const override;

    //- Parallel: whether the decomposed mesh is a uniform Cartesian grid, its lattice (the same on every
    //  processor), and the global ijk of each of this processor's cells ([nCells][3]).
    bool globalLattice() const { return globalLattice_; }
    const denseBed::cfdDem::Lattice& lattice() const { return lattice_; }
    const std::vector<int>& ownIjk() const { return ownIjk_; }
};


class cfdDemCoupling
{
    const fvMesh& mesh_;
    IOdictionary dict_;
    fileName script_;  // the LIGGGHTS input script, for messages
    bool idealGas_ = false;  // equationOfState idealGas
    scalar gasDensity_;      // constant: rho_g; idealGas: rho_g at 1 atm (the drag's unused fallback)
    scalar compressibility_ = 0;  // psi = d rho_g/d p [s2/m2]: M/(R T), 0 for constant
    scalar molarMass_ = 0, temperature_ = 0;
    scalar gasViscosity_;
    scalar minVoidFraction_;
    bool conservative_ = false;  // momentumExchange conservative
    bool forcePolydisperse_ = false;  // benchmarkDisableSkips: Sauter mean also for one diameter
    foamMeshView meshView_;
    std::unique_ptr<denseBed::cfdDem::VoidFractionKernel> kernel_;
    std::unique_ptr<denseBed::liggghts::DemBridge> dem_;
    std::unique_ptr<denseBed::cfdDem::CouplingClock> clock_;
    std::unique_ptr<denseBed::cfdDem::ParticleCellMap> map_;
    std::vector<double> cellSum_, perParticle_;

    // Parallel runs (distributed_): the rank-to-rank map (particles routed to the processors their
    // kernel reaches); map_ is then unused and mapped() is the distributed map's.
    bool distributed_ = false;
    std::unique_ptr<denseBed::cfdDem::DistributedParticleMap> distributed_map_;
    std::vector<double> sendRows_, replyRows_, gasRows_;
    // Parallel runs with purgeWrite: the case's time directories written here (OpenFOAM purges only
    // processor*/<time>; these are purged alike).
    std::vector<fileName> writtenDirs_;
    const denseBed::cfdDem::ParticleCellMap& mapped() const
    {
        return distributed_ ? distributed_map_->map() : *map_;
    }

    // Statistics of the last flow step, for the log.
    denseBed::cfdDem::LimiterReport limiter_;
    scalar volumeError_ = 0;  // |mapped solid volume / particle volume - 1|
    scalar demSeconds_ = 0, mapSeconds_ = 0, gasSeconds_ = 0;  // summed over the run
    // The gas's implicit drag impulse of the last flow step [N s] (all processors), if there was one.
    vector previousGasImpulse_ = Zero;
    bool havePreviousGasImpulse_ = false;

    void updateMap();

public:
    cfdDemCoupling(const fvMesh& mesh, const Time& runTime);
    ~cfdDemCoupling();

    scalar gasViscosity() const { return gasViscosity_; }

    //- equationOfState idealGas: rho_g depends on p.
    bool compressible() const { return idealGas_; }
    //- d rho_g/d p [s2/m2]: M/(R T) for idealGas, 0 for constant.
    dimensionedScalar compressibility() const;
    //- rho_g from the equation of state, cells and patches; idealGas: a FatalError naming the cell or
    //  patch face if p is not a positive absolute pressure.
    void correctGasDensity(const volScalarField& p, volScalarField& rho) const;
    label demStepsPerFlowStep() const { return clock_->demStepsPerFlowStep(); }

    //- Particles -> cells: void fraction, implicit drag coefficient Ksl = sum w K / V
    //  [kg/m3/s] and the K-weighted particle velocity Us.
    void mapParticles(volScalarField& alpha, volScalarField& Ksl, volVectorField& Us);

    //- Cells -> particles (same weights): u_g, eps_g and grad p for the drag fix, and rho_g when the gas
    //  is compressible.
    void setGasAtParticles
    (
        const volVectorField& U,
        const volScalarField& alpha,
        const volVectorField& gradP,
        const volScalarField& rho
    );

    //- Advances the DEM one flow step.
    void evolveDem();

    //- At write times: the DEM restart (liggghts.restart) and a particle snapshot (particles.dump) in
    //  the time directory, so that a run restarted from it continues the same DEM state.
    void write(const Time& runTime);

    //- Total volume of the particles [m3] (for the conservation check; all ranks).
    scalar particleVolume() const;

    //- |mapped solid volume / particle volume - 1| of the last mapParticles (all ranks).
    scalar volumeError() const { return volumeError_; }

    //- The log of a flow step: DEM steps, particles, limiter events and the time split of the run so far
    //  (gasSeconds: the gas solve of this flow step, added to the sum); the momentum exchange: the gas's
    //  implicit drag impulse G = sum Ksl (U - Us) V deltaT with the final U, the particles' drag impulse P
    //  over the sub-cycle and |P - G_prev|/|G_prev|.
    void report
    (
        const volScalarField& alpha,
        const volVectorField& U,
        const volScalarField& Ksl,
        const volVectorField& Us,
        scalar gasSeconds
    );
};

} // End namespace Foam

#endif
