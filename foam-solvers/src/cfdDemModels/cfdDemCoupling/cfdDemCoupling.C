#include "cfdDemCoupling.H"

#include <chrono>
#include <cmath>

#include "coupling/DemBridge.h"
#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/drag/DragLaws.h"

namespace
{
double seconds()
{
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}
}

// * * * * * * * * * * * * * * * * foamMeshView  * * * * * * * * * * * * * * //

Foam::foamMeshView::foamMeshView(const fvMesh& mesh)
:
    mesh_(mesh),
    search_(mesh)
{
    const label n = mesh.nCells();
    centres_.resize(3*n);
    volumes_.resize(n);
    offsets_.assign(n + 1, 0);
    const labelListList& cc = mesh.cellCells();
    forAll(mesh.C(), celli)
    {
        for (direction d = 0; d < 3; ++d)
        {
            centres_[3*celli + d] = mesh.C()[celli][d];
        }
        volumes_[celli] = mesh.V()[celli];
        for (const label nb : cc[celli])
        {
            neighbours_.push_back(nb);
        }
        offsets_[celli + 1] = neighbours_.size();
    }
    // A uniform Cartesian grid? Then cell centres sit on a lattice of the bounding box.
    const boundBox& bb = mesh.bounds();
    if (n > 0)
    {
        scalar minV = gMin(mesh.V()), maxV = gMax(mesh.V());
        // blockMesh writes points with writePrecision digits: volumes agree to ~1e-8, not round-off.
        bool ok = (maxV - minV) <= 1e-6*maxV;
        label total = 1;
        for (direction d = 0; d < 3 && ok; ++d)
        {
            // smallest positive centre spacing along d
            scalar h = GREAT;
            const scalar c0 = mesh.C()[0][d];
            forAll(mesh.C(), celli)
            {
                const scalar dc = mag(mesh.C()[celli][d] - c0);
                if (dc > 1e-9*bb.mag()) h = min(h, dc);
            }
            if (h == GREAT) h = bb.span()[d];
            n_[d] = static_cast<int>(std::round(bb.span()[d]/h));
            h_[d] = bb.span()[d]/n_[d];
            lo_[d] = bb.min()[d];
            ok = n_[d] >= 1 && mag(n_[d]*h_[d] - bb.span()[d]) < 1e-9*bb.mag();
            total *= n_[d];
        }
        ok = ok && total == n;
        if (ok)
        {
            cartesianToCell_.assign(n, -1);
            forAll(mesh.C(), celli)
            {
                int ijk[3];
                for (direction d = 0; d < 3 && ok; ++d)
                {
                    const scalar f = (mesh.C()[celli][d] - lo_[d])/h_[d] - 0.5;
                    ijk[d] = static_cast<int>(std::round(f));
                    ok = mag(f - ijk[d]) < 1e-6 && ijk[d] >= 0 && ijk[d] < n_[d];
                }
                if (!ok) break;
                int& slot = cartesianToCell_[ijk[0] + n_[0]*(ijk[1] + n_[1]*ijk[2])];
                ok = slot < 0;
                slot = celli;
            }
        }
        cartesian_ = ok;
    }
    Info<< "Particle cell search: "
        << (cartesian_ ? "uniform Cartesian grid (O(1))" : "walking mesh search") << endl;

    view_.nCells = n;
    view_.cellCentres = centres_.data();
    view_.cellVolumes = volumes_.data();
    view_.neighbourOffsets = offsets_.data();
    view_.neighbours = neighbours_.data();
}


int Foam::foamMeshView::findCell(const double p[3], int hint) const
{
    if (cartesian_)
    {
        int ijk[3];
        for (int d = 0; d < 3; ++d)
        {
            const double f = (p[d] - lo_[d])/h_[d];
            if (!(f >= 0.0 && f <= n_[d])) return -1;
            ijk[d] = std::min(static_cast<int>(f), n_[d] - 1);
        }
        return cartesianToCell_[ijk[0] + n_[0]*(ijk[1] + n_[1]*ijk[2])];
    }
    return search_.findCell(point(p[0], p[1], p[2]), hint);
}


// * * * * * * * * * * * * * * * * cfdDemCoupling * * * * * * * * * * * * * //

namespace
{
// A scalar entry in (lo, hi], or a fatal IO error naming the key, the value and the range.
Foam::scalar readInRange
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    Foam::scalar lo,
    Foam::scalar hi,
    const char* range,
    const char* unit,
    const Foam::scalar* fallback = nullptr
)
{
    using namespace Foam;
    scalar value = fallback ? *fallback : 0;
    if (!fallback || dict.found(key))
    {
        value = dict.get<scalar>(key);
    }
    if (!(value > lo && value <= hi))
    {
        FatalIOErrorInFunction(dict)
            << key << " = " << value << " is outside " << range << " " << unit
            << exit(FatalIOError);
    }
    return value;
}
}

Foam::cfdDemCoupling::cfdDemCoupling(const fvMesh& mesh, const Time& runTime)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    gasDensity_(readInRange(dict_, "gasDensity", 0, GREAT, "(0, inf)", "kg/m3")),
    gasViscosity_(readInRange(dict_, "gasViscosity", 0, GREAT, "(0, inf)", "Pa s")),
    minVoidFraction_(0.3),
    meshView_(mesh)
{
    const scalar defaultMinVoidFraction = 0.3;
    minVoidFraction_ = readInRange
    (
        dict_, "minVoidFraction", 0.05, 0.9, "(0.05, 0.9]", "(gas volume fraction)", &defaultMinVoidFraction
    );
    const word kernelName(dict_.getOrDefault<word>("voidFractionKernel", "divided"));
    const scalar bandwidth(dict_.getOrDefault<scalar>("kernelBandwidth", 1.0));
    try
    {
        kernel_ = denseBed::cfdDem::makeVoidFractionKernel(kernelName, bandwidth);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << "voidFractionKernel: " << e.what() << exit(FatalIOError);
    }

    const fileName script(runTime.path()/dict_.get<fileName>("liggghtsScript"));
    script_ = script;
    denseBed::liggghts::DragSettings drag;
    drag.law = dict_.getOrDefault<word>("dragModel", "ErgunWenYu");
    try
    {
        denseBed::closures::drag::findDragLaw(drag.law);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_)
            << "dragModel: " << e.what() << exit(FatalIOError);
    }
    drag.gasDensity = gasDensity_;
    drag.gasViscosity = gasViscosity_;
    try
    {
        // Resuming from a written time: the DEM state written there with it.
        const fileName restart(runTime.timePath()/"liggghts.restart");
        const bool resume = isFile(restart);
        if (runTime.value() > 0 && !resume)
        {
            FatalIOErrorInFunction(dict_)
                << "starting at t = " << runTime.timeName() << " but " << restart
                << " does not exist: the DEM state is written with every time directory"
                << exit(FatalIOError);
        }
        dem_ = std::make_unique<denseBed::liggghts::DemBridge>
        (
            MPI_COMM_WORLD, script, (runTime.path()/"log.liggghts"), false,
            resume ? std::string(restart) : std::string("none")
        );
        if (resume)
        {
            Info<< "CFD-DEM coupling: DEM resumed from " << restart << endl;
        }
        dem_->addDrag(drag);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_) << e.what() << exit(FatalIOError);
    }
    try
    {
        clock_ = std::make_unique<denseBed::cfdDem::CouplingClock>
        (
            runTime.deltaTValue(), dem_->timestep()
        );
    }
    catch (const std::exception& e)
    {
        // The two steps come from system/controlDict (deltaT) and the LIGGGHTS script (timestep).
        FatalIOErrorInFunction(runTime.controlDict())
            << e.what() << nl << "    (deltaT: system/controlDict; the DEM timestep: " << script
            << ")" << exit(FatalIOError);
    }
    map_ = std::make_unique<denseBed::cfdDem::ParticleCellMap>(meshView_.view(), meshView_, *kernel_);
    cellSum_.resize(4*mesh.nCells());

    Info<< "CFD-DEM coupling: LIGGGHTS script " << script
        << " (LIGGGHTS log: " << (runTime.path()/"log.liggghts") << ")" << nl
        << "    drag " << drag.law << ", void-fraction kernel " << kernel_->name()
        << ", " << clock_->demStepsPerFlowStep() << " DEM steps of "
        << dem_->timestep() << " s per flow step, " << dem_->globalCount()
        << " particles" << nl << endl;
}


Foam::cfdDemCoupling::~cfdDemCoupling() = default;


void Foam::cfdDemCoupling::write(const Time& runTime)
{
    if (!runTime.writeTime())
    {
        return;
    }
    mkDir(runTime.timePath());
    try
    {
        // Each written to a temporary name and renamed when complete (DemBridge).
        dem_->writeRestart(runTime.timePath()/"liggghts.restart");
        dem_->writeParticles(runTime.timePath()/"particles.dump");
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}


void Foam::cfdDemCoupling::updateMap()
{
    const double t0 = seconds();
    try
    {
        map_->update({dem_->localCount(), dem_->positions(), dem_->radii()});
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << e.what() << nl << "    (the particles come from the LIGGGHTS script " << script_
            << " or its restart file; the gas mesh spans " << mesh_.bounds() << ")"
            << exit(FatalError);
    }
    mapSeconds_ += seconds() - t0;
}


void Foam::cfdDemCoupling::mapParticles
(
    volScalarField& alpha,
    volScalarField& Ksl,
    volVectorField& Us
)
{
    updateMap();
    const double t0 = seconds();
    const std::size_t n = dem_->localCount();
    const label nCells = mesh_.nCells();
    const denseBed::cfdDem::ParticleArrays particles{n, dem_->positions(), dem_->radii()};

    // Solid volume -> void fraction, with overfull cells emptied into their neighbours.
    map_->solidVolume(particles, cellSum_.data());
    scalar mapped = 0;
    for (label celli = 0; celli < nCells; ++celli)
    {
        mapped += cellSum_[celli];
    }
    const scalar inParticles = particleVolume();
    volumeError_ = inParticles > 0 ? mag(returnReduce(mapped, sumOp<scalar>())/inParticles - 1) : 0;
    limiter_ = denseBed::cfdDem::limitSolidsFraction
    (
        meshView_.view(), 1.0 - minVoidFraction_, cellSum_.data()
    );
    forAll(alpha, celli)
    {
        alpha[celli] = 1.0 - cellSum_[celli]/mesh_.V()[celli];
    }
    alpha.correctBoundaryConditions();

    // Drag: Ksl = sum w K / V and Us = sum w K v / sum w K.
    const double* K = dem_->dragCoefficients();
    const double* v = dem_->velocities();
    perParticle_.resize(4*n);
    for (std::size_t a = 0; a < n; ++a)
    {
        perParticle_[4*a] = K[a];
        for (int d = 0; d < 3; ++d)
        {
            perParticle_[4*a + 1 + d] = K[a]*v[3*a + d];
        }
    }
    for (int comp = 0; comp < 4; ++comp)
    {
        std::fill(cellSum_.begin(), cellSum_.begin() + nCells, 0.0);
        map_->scatter(perParticle_.data() + comp, 4, cellSum_.data());
        forAll(Ksl, celli)
        {
            if (comp == 0)
            {
                Ksl[celli] = cellSum_[celli]/mesh_.V()[celli];
            }
            else
            {
                const scalar KV = Ksl[celli]*mesh_.V()[celli];
                Us[celli][comp - 1] = KV > VSMALL ? cellSum_[celli]/KV : 0.0;
            }
        }
    }
    Ksl.correctBoundaryConditions();
    Us.correctBoundaryConditions();
    mapSeconds_ += seconds() - t0;
}


void Foam::cfdDemCoupling::setGasAtParticles
(
    const volVectorField& U,
    const volScalarField& alpha,
    const volVectorField& gradP
)
{
    // The weights of the last mapParticles() are still those of the current particles (nothing moved
    // since); only a changed particle count (insertion, deletion) needs a new map.
    if (map_->count() != dem_->localCount())
    {
        updateMap();
    }
    const double t0 = seconds();
    const std::size_t n = dem_->localCount();
    auto& gas = dem_->gasField();
    gas.resize(n);
    const double* Uc = reinterpret_cast<const double*>(U.primitiveField().cdata());
    const double* gradPc = reinterpret_cast<const double*>(gradP.primitiveField().cdata());
    const double* alphac = alpha.primitiveField().cdata();
    for (int d = 0; d < 3; ++d)
    {
        map_->gather(Uc, 3, d, gas.velocity() + d, 3);
        map_->gather(gradPc, 3, d, gas.pressureGradient() + d, 3);
    }
    map_->gather(alphac, 1, 0, gas.voidFraction(), 1);
    for (std::size_t a = 0; a < n; ++a)
    {
        gas.gasDensity()[a] = gasDensity_;
        gas.gasViscosity()[a] = gasViscosity_;
    }

    // Local Sauter mean <d> = sum V_p / sum (V_p/d_p) over the particles of each cell (thesis Eq. 5.4;
    // the map's kernel weights), for the polydisperse drag laws (y_i = d_i/<d>). Skipped when every
    // particle has the same diameter: then <d> = d and the drag fix uses its own diameter.
    const double* r = dem_->radii();
    scalar rMin = GREAT, rMax = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
        rMin = min(rMin, r[a]);
        rMax = max(rMax, r[a]);
    }
    reduce(rMin, minOp<scalar>());
    reduce(rMax, maxOp<scalar>());
    const bool polydisperse = rMax > rMin*(1 + 1e-12);
    gas.enableSauterDiameter(polydisperse);
    if (polydisperse)
    {
        const label nCells = mesh_.nCells();
        const denseBed::cfdDem::ParticleArrays particles{n, dem_->positions(), r};
        perParticle_.resize(std::max(perParticle_.size(), 4*n));
        for (std::size_t a = 0; a < n; ++a)
        {
            perParticle_[a] = denseBed::closures::sphereVolume(2*r[a])/(2*r[a]);
        }
        double* volume = cellSum_.data();
        double* surface = cellSum_.data() + nCells;
        double* sauter = cellSum_.data() + 2*nCells;
        map_->solidVolume(particles, volume);
        std::fill(surface, surface + nCells, 0.0);
        map_->scatter(perParticle_.data(), 1, surface);
        for (label celli = 0; celli < nCells; ++celli)
        {
            sauter[celli] = surface[celli] > 0 ? volume[celli]/surface[celli] : 0.0;  // 0: own diameter
        }
        map_->gather(sauter, 1, 0, gas.sauterDiameter(), 1);
    }
    // The DEM may reorder its particles during the sub-cycle (sorting, exchange): values go by id.
    gas.setTags(dem_->tags());
    mapSeconds_ += seconds() - t0;
}


void Foam::cfdDemCoupling::evolveDem()
{
    const double t0 = seconds();
    try
    {
        dem_->evolve(clock_->demStepsPerFlowStep());
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    demSeconds_ += seconds() - t0;
}


Foam::scalar Foam::cfdDemCoupling::particleVolume() const
{
    scalar V = 0;
    const double* r = dem_->radii();
    for (std::size_t a = 0; a < dem_->localCount(); ++a)
    {
        V += denseBed::closures::sphereVolume(2*r[a]);
    }
    return returnReduce(V, sumOp<scalar>());
}


void Foam::cfdDemCoupling::report(const volScalarField& alpha, scalar gasSeconds)
{
    gasSeconds_ += gasSeconds;
    const scalar total = demSeconds_ + mapSeconds_ + gasSeconds_;
    Info<< "DEM: " << clock_->demStepsPerFlowStep() << " steps, "
        << dem_->globalCount() << " particles; void fraction "
        << gMin(alpha.primitiveField()) << " .. " << gMax(alpha.primitiveField())
        << ", limiter " << limiter_.overfullCells << " cells, mapped/particle volume - 1 = "
        << volumeError_ << "; time DEM "
        << 100*demSeconds_/max(total, SMALL) << "%, mapping "
        << 100*mapSeconds_/max(total, SMALL) << "%, gas "
        << 100*gasSeconds_/max(total, SMALL) << "%" << endl;
}
