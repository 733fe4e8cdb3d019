// denseLiggghts: the LIGGGHTS executable with denseBed's styles registered. Same command line as
// `liggghts` (-in, -var, -log, -echo, -screen, ...: LIGGGHTS parses them itself); any stock script
// runs unchanged, serial or under mpirun.
#include <mpi.h>

#include "input.h"
#include "lammps.h"
#include "registerStyles.h"

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    denseBed::liggghts::registerStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
