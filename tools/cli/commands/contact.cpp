// denseBed contact: the derived spring-dashpot parameters of thesis Table 2.1 for one material pair.
#include <iostream>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/closures/contact/SpringDashpot.h"
#include "denseBed/closures/core/Constants.h"

namespace denseBed::cli {

namespace {

namespace ct = closures::contact;

const char* help =
    "usage: denseBed contact [options]\n"
    "\n"
    "Linear spring-dashpot + Coulomb slider (thesis Table 2.1): damping from e_n and e_t, k_t from k_n\n"
    "(equal normal and tangential periods, T1-11), contact times and a DEM step of t_c/steps.\n"
    "Without --kn: the contact parameters of the thesis chapters (models.md §2.4.1).\n"
    "\n"
    "options:\n"
    "  --kn k           normal stiffness [N/m]\n"
    "  --en e           normal restitution (default 0.97)\n"
    "  --et e           tangential restitution (default 0.33)\n"
    "  --friction mu    Coulomb friction coefficient (default 0.1)\n"
    "  --diameter d     particle diameter [m] (default 1.5e-3)\n"
    "  --density rho    particle density [kg/m^3] (default 2526)\n"
    "  --partner p      'particle' (equal sphere, default) or 'wall'\n"
    "  --steps n        DEM steps per normal contact (default 20)\n"
    "  --speed v        approach speed for the overlap estimate [m/s] (default 1)\n"
    "  --csv            CSV instead of an aligned table\n";

struct Row {
    double d, kn, en, et, mu;
};

}  // namespace

int contactCommand(int argc, char** argv) {
    CliArgs args("contact", argc, argv, {"csv", "help"});
    if (args.flag("help")) {
        std::cout << help;
        return 0;
    }
    args.rejectUnknown({"kn", "en", "et", "friction", "diameter", "density", "partner", "steps", "speed"});
    const double rho = args.number("density", 2526);
    const double steps = args.number("steps", 20);
    const double speed = args.number("speed", 1.0);
    const std::string partner = args.word("partner", "particle");
    if (partner != "particle" && partner != "wall")
        throw UsageError("denseBed contact: --partner expects 'particle' or 'wall', got '" + partner + "'");

    std::vector<Row> rows;
    if (args.has("kn")) {
        rows.push_back({args.number("diameter", 1.5e-3), args.number("kn"), args.number("en", 0.97),
                        args.number("et", 0.33), args.number("friction", 0.1)});
    } else {  // Tables 2.5, 3.3/5.2, 4.2/4.3, 5.4 (models.md §2.4.1)
        rows = {{1.0e-3, 7000, 0.97, 0.33, 0.1},  {1.5e-3, 9000, 0.97, 0.33, 0.1}, {1.5e-3, 9000, 0.97, 1.0, 0.0},
                {2.0e-3, 10000, 0.97, 0.33, 0.1}, {2.5e-3, 5000, 0.97, 0.33, 0.1}, {3.0e-3, 19000, 0.97, 0.33, 0.1}};
    }
    Table t({"d[m]", "kn[N/m]", "en", "et", "mu", "kt[N/m]", "eta_n[kg/s]", "eta_t[kg/s]", "t_n[s]", "t_t[s]",
             "dt_DEM[s]", "overlap_max[m]"});
    for (const Row& r : rows) {
        const double m = rho * closures::sphereVolume(r.d);
        const double mab = partner == "wall" ? ct::reducedMassWithWall(m) : ct::reducedMass(m, m);
        const auto p = ct::springDashpot(r.kn, r.en, r.et, r.mu, mab);
        t.addRow({fmt(r.d), fmt(r.kn), fmt(r.en), fmt(r.et), fmt(r.mu), fmt(p.tangentialStiffness, 5),
                  fmt(p.normalDamping, 4), fmt(p.tangentialDamping, 4), fmt(p.normalContactTime, 4),
                  fmt(p.tangentialContactTime, 4), fmt(ct::recommendedTimeStep(p.normalContactTime, steps), 3),
                  fmt(ct::maximumOverlap(r.kn, mab, speed), 3)});
    }
    t.print(args.flag("csv"));
    return 0;
}

}  // namespace denseBed::cli
