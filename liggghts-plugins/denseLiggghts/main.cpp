// denseLiggghts: the LIGGGHTS executable with denseBed's styles registered. Same command line as
// `liggghts` (-in, -var, -log, -echo, -screen, ...: LIGGGHTS parses them itself); any stock script
// runs unchanged, serial or under mpirun.
#include <mpi.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "input.h"
#include "lammps.h"
#include "registerStyles.h"

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    // LIGGGHTS aborts on a missing -in script with MPI_ABORT and, with the screen off, no word: name it.
    for (int i = 1; i + 1 < argc; ++i) {
        const std::string a = argv[i];
        if (a != "-in" && a != "-i") continue;
        std::FILE* f = std::fopen(argv[i + 1], "r");
        if (f) {
            std::fclose(f);
            continue;
        }
        const int err = errno;
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        if (rank == 0)
            std::fprintf(stderr, "denseLiggghts: cannot open the input script '%s' given with %s (%s)\n", argv[i + 1], a.c_str(),
                         std::strerror(err));
        MPI_Finalize();
        return 1;
    }
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    denseBed::liggghts::registerStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
