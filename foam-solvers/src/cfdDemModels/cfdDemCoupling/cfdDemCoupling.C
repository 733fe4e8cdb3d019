#include "cfdDemCoupling.H"

#include <chrono>
#include <cmath>

#include "coupling/DemBridge.h"
#include "denseBed/closures/core/Constants.h"
#include "denseBed/closures/drag/DragLaws.h"
#include "denseBed/closures/gas/IdealGas.h"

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
    if (Pstream::parRun())
    {
        detectGlobalLattice();
    }
    else if (n > 0)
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
    if (Pstream::parRun())
    {
        Info<< "Particle cell search: "
            << (globalLattice_ ? "uniform Cartesian grid over all processors (O(1))" : "none (not a uniform grid)")
            << endl;
    }
    else
    {
        Info<< "Particle cell search: "
            << (cartesian_ ? "uniform Cartesian grid (O(1))" : "walking mesh search") << endl;
    }

    view_.nCells = n;
    view_.cellCentres = centres_.data();
    view_.cellVolumes = volumes_.data();
    view_.neighbourOffsets = offsets_.data();
    view_.neighbours = neighbours_.data();
}


void Foam::foamMeshView::detectGlobalLattice()
{
    // The same lattice on every processor: the global bounding box (polyMesh::bounds() is reduced), the
    // cell size from the points of each processor's first cell (the smallest over processors), n =
    // span/size rounded and h = span/n, the numbers the serial search computes for the undecomposed mesh.
    const boundBox& bb = mesh_.bounds();
    const label n = mesh_.nCells();
    const scalar minV = gMin(mesh_.V()), maxV = gMax(mesh_.V());
    bool ok = (maxV - minV) <= 1e-6*maxV;
    vector size(GREAT, GREAT, GREAT);
    if (n > 0)
    {
        boundBox cellBox(mesh_.points(), mesh_.cellPoints()[0], false);
        size = cellBox.span();
    }
    reduce(size, minOp<vector>());
    label total = 1;
    for (direction d = 0; d < 3 && ok; ++d)
    {
        ok = size[d] > 0 && size[d] < GREAT;
        if (!ok) break;
        lattice_.n[d] = static_cast<int>(std::round(bb.span()[d]/size[d]));
        ok = lattice_.n[d] >= 1;
        if (!ok) break;
        lattice_.h[d] = bb.span()[d]/lattice_.n[d];
        lattice_.lo[d] = bb.min()[d];
        ok = mag(lattice_.n[d]*lattice_.h[d] - bb.span()[d]) < 1e-9*bb.mag()
          && mag(size[d] - lattice_.h[d]) < 1e-6*lattice_.h[d];
        total *= lattice_.n[d];
    }
    ok = ok && returnReduce(n, sumOp<label>()) == total;
    std::vector<int> ijk(3*n);
    for (label celli = 0; celli < n && ok; ++celli)
    {
        for (direction d = 0; d < 3 && ok; ++d)
        {
            const scalar f = (mesh_.C()[celli][d] - lattice_.lo[d])/lattice_.h[d] - 0.5;
            ijk[3*celli + d] = static_cast<int>(std::round(f));
            ok = mag(f - ijk[3*celli + d]) < 1e-6 && ijk[3*celli + d] >= 0 && ijk[3*celli + d] < lattice_.n[d];
        }
    }
    if (ok)
    {
        ownIjk_ = ijk;
    }
    globalLattice_ = returnReduce(ok, andOp<bool>());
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
    gasDensity_(0),
    gasViscosity_(readInRange(dict_, "gasViscosity", 0, GREAT, "(0, inf)", "Pa s")),
    minVoidFraction_(0.3),
    meshView_(mesh)
{
    // The gas equation of state (models.md §2.1): constant rho_g, or the thesis' isothermal ideal gas.
    const word eos(dict_.getOrDefault<word>("equationOfState", "constant"));
    if (eos == "constant")
    {
        gasDensity_ = readInRange(dict_, "gasDensity", 0, GREAT, "(0, inf)", "kg/m3");
    }
    else if (eos == "idealGas")
    {
        if (dict_.found("gasDensity"))
        {
            FatalIOErrorInFunction(dict_)
                << "gasDensity is set with equationOfState idealGas: the density is then p M/(R T) from "
                << "molarMass and temperature; remove gasDensity, or use equationOfState constant"
                << exit(FatalIOError);
        }
        namespace gas = denseBed::closures::gas;
        const scalar air = gas::airMolarMass, room = gas::roomTemperature;
        molarMass_ = readInRange(dict_, "molarMass", 0, GREAT, "(0, inf)", "kg/mol", &air);
        temperature_ = readInRange(dict_, "temperature", 0, GREAT, "(0, inf)", "K", &room);
        compressibility_ = gas::idealGasCompressibility(molarMass_, temperature_);
        gasDensity_ = gas::idealGasDensity(101325.0, molarMass_, temperature_);
        idealGas_ = true;
        Info<< "couplingProperties: equationOfState idealGas, rho_g = p M/(R T) with M = " << molarMass_
            << " kg/mol, T = " << temperature_ << " K (" << gasDensity_ << " kg/m3 at 101325 Pa); "
            << "p is the absolute pressure" << endl;
    }
    else
    {
        FatalIOErrorInFunction(dict_)
            << "equationOfState: unknown '" << eos << "' (valid: constant, idealGas) in "
            << dict_.objectPath() << exit(FatalIOError);
    }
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

    // The case's own directory also in a parallel run (not processorN/): one LIGGGHTS script, log and
    // restart file per case, read and written by LIGGGHTS' rank 0.
    const fileName casePath(runTime.globalPath());
    const fileName script(casePath/dict_.get<fileName>("liggghtsScript"));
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
    {
        const word exchange(dict_.getOrDefault<word>("momentumExchange", "conservative"));
        if (exchange != "conservative" && exchange != "semiImplicit")
        {
            FatalIOErrorInFunction(dict_)
                << "momentumExchange: unknown mode '" << exchange << "' (valid: conservative, semiImplicit) in "
                << dict_.objectPath() << exit(FatalIOError);
        }
        conservative_ = exchange == "conservative";
        drag.conservative = conservative_;
    }
    // demSetup minimal (default): a full LIGGGHTS set-up only on the first sub-cycle and after a write,
    // else only the forces anew; full: before every sub-cycle (DemBridge::evolve, docs/cfd-dem.md).
    const word demSetup(dict_.getOrDefault<word>("demSetup", "minimal"));
    if (demSetup != "minimal" && demSetup != "full")
    {
        FatalIOErrorInFunction(dict_)
            << "demSetup: unknown mode '" << demSetup << "' (valid: minimal, full) in "
            << dict_.objectPath() << exit(FatalIOError);
    }
    // Benchmarking only (issue 9 §2, bench/skip): the monodisperse skip of the Sauter mean switched off.
    forcePolydisperse_ = dict_.getOrDefault<Switch>("benchmarkDisableSkips", false);
    if (forcePolydisperse_)
    {
        Info<< "couplingProperties: benchmarkDisableSkips yes: the local Sauter mean is computed even when "
            << "all particles have one diameter (benchmarking the skip; results agree to round-off)" << endl;
    }
    try
    {
        // Resuming from a written time: the DEM state written there with it.
        const fileName restart(casePath/runTime.timeName()/"liggghts.restart");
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
            MPI_COMM_WORLD, script, (casePath/"log.liggghts"), false,
            resume ? std::string(restart) : std::string("none")
        );
        if (resume)
        {
            Info<< "CFD-DEM coupling: DEM resumed from " << restart << endl;
        }
        dem_->addDrag(drag);
        dem_->setDemSetup
        (
            demSetup == "full"
          ? denseBed::liggghts::DemBridge::DemSetup::full
          : denseBed::liggghts::DemBridge::DemSetup::minimal
        );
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
    cellSum_.resize(4*mesh.nCells());
    distributed_ = Pstream::parRun();
    if (distributed_)
    {
        if (!meshView_.globalLattice())
        {
            FatalErrorInFunction
                << "denseDemFoam -parallel needs a uniform Cartesian gas mesh (equal cubes or boxes on one "
                << "lattice, e.g. one blockMesh block without grading): its lattice makes every processor "
                << "put a particle's sub-volumes in the same cells. The mesh of " << runTime.globalPath()
                << " is not one. Remedy: such a mesh, or a serial run" << exit(FatalError);
        }
        try
        {
            distributed_map_ = std::make_unique<denseBed::cfdDem::DistributedParticleMap>
            (
                MPI_COMM_WORLD, meshView_.lattice(), meshView_.ownIjk().data(), mesh.nCells(), *kernel_
            );
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
    }
    else
    {
        map_ = std::make_unique<denseBed::cfdDem::ParticleCellMap>(meshView_.view(), meshView_, *kernel_);
    }

    Info<< "CFD-DEM coupling: LIGGGHTS script " << script
        << " (LIGGGHTS log: " << (casePath/"log.liggghts") << ")" << nl
        << "    drag " << drag.law << ", void-fraction kernel " << kernel_->name()
        << ", momentum exchange " << (conservative_ ? "conservative" : "semiImplicit")
        << ", DEM set-up " << demSetup
        << ", " << clock_->demStepsPerFlowStep() << " DEM steps of "
        << dem_->timestep() << " s per flow step, " << dem_->globalCount()
        << " particles" << nl;
    if (distributed_)
    {
        const denseBed::cfdDem::Lattice& l = meshView_.lattice();
        Info<< "    parallel: " << Pstream::nProcs() << " processors; gas lattice " << l.n[0] << " x " << l.n[1]
            << " x " << l.n[2] << " cells; particles go rank to rank (no global gather); the solids limiter "
            << "redistributes inside each processor's cells" << nl;
    }
    Info<< endl;
}


Foam::cfdDemCoupling::~cfdDemCoupling() = default;


void Foam::cfdDemCoupling::write(const Time& runTime)
{
    if (!runTime.writeTime())
    {
        return;
    }
    // In the case's time directory also in a parallel run (written by LIGGGHTS' rank 0, read by all at a
    // restart): <case>/<time>/liggghts.restart next to the processor*/<time> fields, and next to the
    // fields again after reconstructPar.
    const fileName dir(runTime.globalPath()/runTime.timeName());
    if (Pstream::master())
    {
        mkDir(dir);
    }
    try
    {
        // Each written to a temporary name and renamed when complete (DemBridge).
        dem_->writeRestart(dir/"liggghts.restart");
        dem_->writeParticles(dir/"particles.dump");
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    // purgeWrite N: OpenFOAM keeps the last N time directories; in a parallel run it removes only
    // processor*/<time>, so the DEM files of <case>/<time> go here (serial: <case>/<time> is the time
    // directory OpenFOAM removes).
    const label purge = runTime.controlDict().getOrDefault<label>("purgeWrite", 0);
    if (Pstream::parRun() && purge > 0)
    {
        if (writtenDirs_.empty() || writtenDirs_.back() != dir)
        {
            writtenDirs_.push_back(dir);
        }
        while (label(writtenDirs_.size()) > purge)
        {
            const fileName old(writtenDirs_.front());
            writtenDirs_.erase(writtenDirs_.begin());
            if (Pstream::master())
            {
                rm(old/"liggghts.restart");
                rm(old/"particles.dump");
                if (readDir(old, fileName::FILE).empty() && readDir(old, fileName::DIRECTORY).empty())
                {
                    rmDir(old);
                }
            }
        }
    }
}


void Foam::cfdDemCoupling::updateMap()
{
    const double t0 = seconds();
    if (distributed_)
    {
        // DEM rank -> gas ranks: centre, radius, K and velocity of each particle, to the processors whose
        // cells its kernel can reach (DistributedParticleMap).
        const std::size_t n = dem_->localCount();
        const double* x = dem_->positions();
        const double* r = dem_->radii();
        const double* K = dem_->dragCoefficients();
        const double* v = dem_->velocities();
        sendRows_.resize(8*n);
        for (std::size_t a = 0; a < n; ++a)
        {
            double* row = sendRows_.data() + 8*a;
            row[0] = x[3*a];
            row[1] = x[3*a + 1];
            row[2] = x[3*a + 2];
            row[3] = r[a];
            row[4] = K[a];
            row[5] = v[3*a];
            row[6] = v[3*a + 1];
            row[7] = v[3*a + 2];
        }
        try
        {
            distributed_map_->update(n, sendRows_.data(), 8, dem_->tags());
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << nl << "    (processor " << Pstream::myProcNo() << "; the particles come from "
                << "the LIGGGHTS script " << script_ << " or its restart file; the gas mesh spans "
                << mesh_.bounds() << ")" << exit(FatalError);
        }
        mapSeconds_ += seconds() - t0;
        return;
    }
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
    // The particles mapped here: this rank's DEM particles (serial), or those it received (parallel).
    const std::size_t n = distributed_ ? distributed_map_->receivedCount() : dem_->localCount();
    const label nCells = mesh_.nCells();
    const denseBed::cfdDem::ParticleArrays particles =
        distributed_ ? distributed_map_->receivedParticles()
                     : denseBed::cfdDem::ParticleArrays{n, dem_->positions(), dem_->radii()};
    const double* received = distributed_ ? distributed_map_->receivedRows() : nullptr;
    const denseBed::cfdDem::ParticleCellMap& map = mapped();

    // Solid volume -> void fraction, with overfull cells emptied into their neighbours.
    map.solidVolume(particles, cellSum_.data());
    scalar mappedVolume = 0;
    for (label celli = 0; celli < nCells; ++celli)
    {
        mappedVolume += cellSum_[celli];
    }
    const scalar inParticles = particleVolume();
    volumeError_ = inParticles > 0 ? mag(returnReduce(mappedVolume, sumOp<scalar>())/inParticles - 1) : 0;
    // Parallel: inside this processor's cells only (meshView_ has no processor-face neighbours), which
    // conserves each processor's solids; its errors say so.
    try
    {
        limiter_ = denseBed::cfdDem::limitSolidsFraction
        (
            meshView_.view(), 1.0 - minVoidFraction_, cellSum_.data()
        );
    }
    catch (const std::exception& e)
    {
        if (!distributed_)
        {
            throw;
        }
        FatalErrorInFunction
            << e.what() << nl << "    (processor " << Pstream::myProcNo() << ": in a parallel run the limiter "
            << "redistributes inside each processor's part of the mesh only; \"the mesh\" is that part. "
            << "Remedy also: another decomposition in system/decomposeParDict)" << exit(FatalError);
    }
    forAll(alpha, celli)
    {
        alpha[celli] = 1.0 - cellSum_[celli]/mesh_.V()[celli];
    }
    alpha.correctBoundaryConditions();

    // Drag: Ksl = sum w K / V and Us = sum w K v / sum w K.
    perParticle_.resize(4*n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const double K = distributed_ ? received[8*a + 4] : dem_->dragCoefficients()[a];
        const double* v = distributed_ ? received + 8*a + 5 : dem_->velocities() + 3*a;
        perParticle_[4*a] = K;
        for (int d = 0; d < 3; ++d)
        {
            perParticle_[4*a + 1 + d] = K*v[d];
        }
    }
    for (int comp = 0; comp < 4; ++comp)
    {
        std::fill(cellSum_.begin(), cellSum_.begin() + nCells, 0.0);
        map.scatter(perParticle_.data() + comp, 4, cellSum_.data());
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


Foam::dimensionedScalar Foam::cfdDemCoupling::compressibility() const
{
    return dimensionedScalar("psi", dimDensity/dimPressure, compressibility_);
}


void Foam::cfdDemCoupling::correctGasDensity(const volScalarField& p, volScalarField& rho) const
{
    if (!idealGas_)
    {
        rho == dimensionedScalar("rho", dimDensity, gasDensity_);
        return;
    }
    // rho_g = psi p (closures::gas::idealGasDensity); a pressure that is not positive is a gauge
    // pressure in the case, or a solver failure: stop with where it is.
    const auto check = [&](const scalarField& pf, const word& where)
    {
        forAll(pf, i)
        {
            if (!(pf[i] > 0) || !std::isfinite(pf[i]))
            {
                FatalErrorInFunction
                    << "equationOfState idealGas: p = " << pf[i] << " Pa in " << where << " " << i
                    << " at t = " << mesh_.time().timeName() << "; p must be the absolute pressure "
                    << "(set 0/p in Pa, e.g. 101325 at the outlet), or use equationOfState constant in "
                    << dict_.objectPath() << exit(FatalError);
            }
        }
    };
    check(p.primitiveField(), "cell");
    forAll(p.boundaryField(), patchi)
    {
        check(p.boundaryField()[patchi], "face of patch " + p.boundaryField()[patchi].patch().name() + ",");
    }
    rho == compressibility()*p;
}


void Foam::cfdDemCoupling::setGasAtParticles
(
    const volVectorField& U,
    const volScalarField& alpha,
    const volVectorField& gradP,
    const volScalarField& rho
)
{
    // The weights of the last mapParticles() are still those of the current particles (nothing moved
    // since); only a changed particle count (insertion, deletion) needs a new map.
    if ((distributed_ ? distributed_map_->exchange().localCount() : map_->count()) != dem_->localCount())
    {
        updateMap();
    }
    const double t0 = seconds();
    const std::size_t n = dem_->localCount();
    // Mapped particles: the local ones (serial) or the received ones (parallel).
    const std::size_t m = distributed_ ? distributed_map_->receivedCount() : n;
    const denseBed::cfdDem::ParticleArrays particles =
        distributed_ ? distributed_map_->receivedParticles()
                     : denseBed::cfdDem::ParticleArrays{n, dem_->positions(), dem_->radii()};
    const double* r = particles.radius;
    const denseBed::cfdDem::ParticleCellMap& map = mapped();
    const double* Uc = reinterpret_cast<const double*>(U.primitiveField().cdata());
    const double* gradPc = reinterpret_cast<const double*>(gradP.primitiveField().cdata());
    const double* alphac = alpha.primitiveField().cdata();
    const double* rhoc = rho.primitiveField().cdata();

    // Local Sauter mean <d> = sum V_p / sum (V_p/d_p) over the particles of each cell (thesis Eq. 5.4;
    // the map's kernel weights), for the polydisperse drag laws (y_i = d_i/<d>). Skipped when every
    // particle has the same diameter: then <d> = d and the drag fix uses its own diameter.
    const double* rDem = dem_->radii();
    scalar rMin = GREAT, rMax = 0;
    for (std::size_t a = 0; a < n; ++a)
    {
        rMin = min(rMin, rDem[a]);
        rMax = max(rMax, rDem[a]);
    }
    reduce(rMin, minOp<scalar>());
    reduce(rMax, maxOp<scalar>());
    const bool polydisperse = forcePolydisperse_ || rMax > rMin*(1 + 1e-12);
    const double* sauter = nullptr;
    if (polydisperse)
    {
        const label nCells = mesh_.nCells();
        perParticle_.resize(std::max(perParticle_.size(), 4*m));
        for (std::size_t a = 0; a < m; ++a)
        {
            perParticle_[a] = denseBed::closures::sphereVolume(2*r[a])/(2*r[a]);
        }
        double* volume = cellSum_.data();
        double* surface = cellSum_.data() + nCells;
        double* cellSauter = cellSum_.data() + 2*nCells;
        map.solidVolume(particles, volume);
        std::fill(surface, surface + nCells, 0.0);
        map.scatter(perParticle_.data(), 1, surface);
        for (label celli = 0; celli < nCells; ++celli)
        {
            cellSauter[celli] = surface[celli] > 0 ? volume[celli]/surface[celli] : 0.0;  // 0: own diameter
        }
        sauter = cellSauter;
    }

    const auto gas = dem_->gasAtParticles(polydisperse, idealGas_);
    if (!distributed_)
    {
        for (int d = 0; d < 3; ++d)
        {
            map.gather(Uc, 3, d, gas.velocity + d, 3);
            map.gather(gradPc, 3, d, gas.pressureGradient + d, 3);
        }
        map.gather(alphac, 1, 0, gas.voidFraction, 1);
        if (polydisperse)
        {
            map.gather(sauter, 1, 0, gas.sauterDiameter, 1);
        }
        if (idealGas_)
        {
            map.gather(rhoc, 1, 0, gas.gasDensity, 1);
        }
    }
    else
    {
        // Each gas rank: the partial sums over its own cells for the particles it received; back to the
        // particles' DEM ranks, which add them (ParticleExchange::reverseSum).
        // Row: u_g (3), grad p (3), eps_g, then <d> and rho_g where needed.
        const int width = 7 + (polydisperse ? 1 : 0) + (idealGas_ ? 1 : 0);
        const int rhoColumn = polydisperse ? 8 : 7;
        replyRows_.resize(width*m);
        for (int d = 0; d < 3; ++d)
        {
            map.gather(Uc, 3, d, replyRows_.data() + d, width);
            map.gather(gradPc, 3, d, replyRows_.data() + 3 + d, width);
        }
        map.gather(alphac, 1, 0, replyRows_.data() + 6, width);
        if (polydisperse)
        {
            map.gather(sauter, 1, 0, replyRows_.data() + 7, width);
        }
        if (idealGas_)
        {
            map.gather(rhoc, 1, 0, replyRows_.data() + rhoColumn, width);
        }
        gasRows_.resize(width*n);
        try
        {
            distributed_map_->exchange().reverseSum(replyRows_.data(), width, gasRows_.data());
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        for (std::size_t a = 0; a < n; ++a)
        {
            const double* row = gasRows_.data() + width*a;
            for (int d = 0; d < 3; ++d)
            {
                gas.velocity[3*a + d] = row[d];
                gas.pressureGradient[3*a + d] = row[3 + d];
            }
            gas.voidFraction[a] = row[6];
            if (polydisperse)
            {
                gas.sauterDiameter[a] = row[7];
            }
            if (idealGas_)
            {
                gas.gasDensity[a] = row[rhoColumn];
            }
        }
    }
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


void Foam::cfdDemCoupling::report
(
    const volScalarField& alpha,
    const volVectorField& U,
    const volScalarField& Ksl,
    const volVectorField& Us,
    scalar gasSeconds
)
{
    gasSeconds_ += gasSeconds;
    // Global: the limiter's cells summed over the processors, the time shares of the slowest processor.
    const label overfull = returnReduce(label(limiter_.overfullCells), sumOp<label>());
    const scalar dem = returnReduce(demSeconds_, maxOp<scalar>());
    const scalar map = returnReduce(mapSeconds_, maxOp<scalar>());
    const scalar gas = returnReduce(gasSeconds_, maxOp<scalar>());
    const scalar total = dem + map + gas;
    Info<< "DEM: " << clock_->demStepsPerFlowStep() << " steps, "
        << dem_->globalCount() << " particles; void fraction "
        << gMin(alpha.primitiveField()) << " .. " << gMax(alpha.primitiveField())
        << ", limiter " << overfull << " cells, mapped/particle volume - 1 = "
        << volumeError_ << "; time DEM "
        << 100*dem/max(total, SMALL) << "%, mapping "
        << 100*map/max(total, SMALL) << "%, gas "
        << 100*gas/max(total, SMALL) << "%" << endl;
    if (distributed_)
    {
        // Where the particles are: the DEM ranks' shares (they change as particles migrate) and the
        // copies sent to the gas ranks (more than the particles: some straddle a processor boundary).
        const label local = label(dem_->localCount());
        Info<< "    parallel: particles per DEM rank " << returnReduce(local, minOp<label>()) << " .. "
            << returnReduce(local, maxOp<label>()) << ", copies sent to gas ranks "
            << returnReduce(label(distributed_map_->exchange().sentCount()), sumOp<label>()) << endl;
    }

    // Momentum exchange. G: what the gas's implicit drag -Ksl (U - Us) took from it this flow step, with the
    // final U of the PIMPLE loop (UEqn.H). P: what the drag gave the particles over this sub-cycle (fix
    // drag/dense, sum of drag times kick). Conservative: P pairs with the G of the previous flow step.
    const vector G
    (
        mesh_.time().deltaTValue()
       *gSum(Ksl.primitiveField()*mesh_.V().field()*(U.primitiveField() - Us.primitiveField()))
    );
    const denseBed::liggghts::ExchangeReport ex = dem_->exchangeReport();
    const vector P(ex.impulse[0], ex.impulse[1], ex.impulse[2]);
    Info<< "    momentum exchange " << (conservative_ ? "conservative" : "semiImplicit")
        << ": gas drag impulse G = " << G << " N s, particle drag impulse P = " << P
        << " N s, |P - G_prev|/|G_prev| = ";
    if (havePreviousGasImpulse_ && mag(previousGasImpulse_) > 0)
    {
        Info<< mag(P - previousGasImpulse_)/mag(previousGasImpulse_);
    }
    else
    {
        Info<< "n/a (no gas impulse before this flow step)";
    }
    if (conservative_)
    {
        Info<< "; max K dt_flow/m " << ex.worstRatio;
    }
    Info<< endl;
    if (conservative_ && ex.semiImplicit > 0)
    {
        Info<< "    momentum exchange conservative: " << ex.semiImplicit << " of "
            << ex.frozen + ex.semiImplicit << " particles semi-implicit in this flow step: ";
        if (ex.noCoefficients)
        {
            Info<< "no drag coefficients mapped before it (the first flow step of a run not resumed from a "
                << "liggghts.restart that holds them, or particles inserted or deleted), so P does not pair "
                << "with G_prev";
        }
        else
        {
            Info<< "K dt_flow/m >= 1, where the frozen drag (explicit over the flow step) would reverse the slip "
                << "(worst: particle " << ex.worstTag << ", K = " << ex.worstK << " kg/s, m = " << ex.worstMass
                << " kg, dt_flow = " << ex.flowStep << " s, K dt_flow/m = " << ex.worstRatio << "); their P "
                << "is not G. Remedy: a smaller deltaT in system/controlDict, or momentumExchange semiImplicit";
        }
        Info<< endl;
    }
    previousGasImpulse_ = G;
    havePreviousGasImpulse_ = true;
}
