// Issue 9 §2 "closures not selected cost nothing in the hot loops": the drag law of fix drag/dense is
// selected once (drag::findDragLaw in the constructor, a function pointer in the loop). This program does
// fix drag/dense's per-particle drag evaluation (DragState::polydisperse, law.evaluate, particleDragCoefficient)
// over a bed of particles, with the law selected once (mode "once", what the code does) or looked up by
// name for every particle (mode "perParticle", the skip disabled). Prints the checksum of K (bitwise the
// same in both modes). Built and run by bench/skip/run_skip.sh.
//   dragSelection <once|perParticle> <law> <particles> <steps>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "denseBed/closures/drag/DragLaws.h"

namespace drag = denseBed::closures::drag;

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: %s <once|perParticle> <law> <particles> <steps>\n", argv[0]);
        return 2;
    }
    const bool once = std::strcmp(argv[1], "once") == 0;
    const std::string name = argv[2];
    const int n = std::atoi(argv[3]), steps = std::atoi(argv[4]);
    std::vector<double> phi(n), slip(n), d(n), K(n);
    for (int i = 0; i < n; ++i) {  // a bed state: solids fraction 0.05 .. 0.55, slip 0.1 .. 1.5 m/s
        phi[i] = 0.05 + 0.5 * ((i * 7919) % 1000) / 1000.0;
        slip[i] = 0.1 + 1.4 * ((i * 104729) % 1000) / 1000.0;
        d[i] = 2.5e-3;
    }
    const drag::DragLawEntry selected = drag::findDragLaw(name);
    double checksum = 0.0;
    for (int s = 0; s < steps; ++s) {
        for (int i = 0; i < n; ++i) {
            const drag::DragLawEntry law = once ? selected : drag::findDragLaw(name);
            const auto state = drag::DragState::polydisperse(phi[i], phi[i], slip[i], d[i], d[i], 1.2, 1.8e-5);
            K[i] = drag::particleDragCoefficient(state, law.evaluate(state).F);
        }
        for (int i = 0; i < n; ++i) checksum += K[i];
    }
    std::printf("checksum %.17g\n", checksum);
    return 0;
}
