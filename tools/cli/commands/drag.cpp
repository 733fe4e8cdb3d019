// denseBed drag: F and beta of every drag law at a given solids fraction and Reynolds number.
#include <iostream>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/closures/drag/DragLaws.h"

namespace denseBed::cli {

namespace {

namespace dg = closures::drag;

const std::string help() {
    return "usage: denseBed drag [options]\n"
           "\n"
           "Dimensionless drag F = F_d/(3 pi mu d eps |u-v|) and exchange coefficient\n"
           "beta = 18 mu eps_g eps_i F/d^2 (thesis Eqs. 2.6-2.7) of each drag law.\n"
           "\n"
           "options:\n"
           "  --model name      one law, or 'all' (default). Laws: " + dg::dragLawNames() + "\n"
           "  --list            list the laws with their sources\n"
           "  --phi p[,p2,..]   solids fraction(s) (default 0.1,0.4,0.55,0.6)\n"
           "  --Re r[,r2,..]    porosity-weighted Reynolds number(s) eps rho |u-v| d/mu, with d the particle's\n"
           "                    own diameter (default: paired with --phi, 10,100,200,50)\n"
           "  --diameter d      particle diameter [m] (default 1.5e-3)\n"
           "  --y y             polydispersity ratio d/<d> (default 1)\n"
           "  --gas-density r   [kg/m^3] (default 1.2)\n"
           "  --gas-viscosity m [Pa s] (default 1.8e-5)\n"
           "  --csv             CSV instead of an aligned table\n";
}

}  // namespace

int dragCommand(int argc, char** argv) {
    CliArgs args("drag", argc, argv, {"csv", "help", "list"});
    if (args.flag("help")) {
        std::cout << help();
        return 0;
    }
    args.rejectUnknown({"model", "phi", "Re", "diameter", "y", "gas-density", "gas-viscosity"});
    const bool csv = args.flag("csv");
    if (args.flag("list")) {
        Table t({"name", "source"});
        for (const auto& law : dg::dragLawTable()) t.addRow({law.name, law.citation});
        t.print(csv);
        return 0;
    }
    std::vector<dg::DragLawEntry> laws;
    const std::string model = args.word("model", "all");
    if (model == "all")
        laws = dg::dragLawTable();
    else
        laws.push_back(dg::findDragLaw(model));

    const std::vector<double> phi = args.numbers("phi", {0.1, 0.4, 0.55, 0.6});
    std::vector<double> Re = args.numbers("Re", {10, 100, 200, 50});
    if (!args.has("Re") && args.has("phi")) Re.assign(phi.size(), 10.0);
    if (Re.size() == 1) Re.assign(phi.size(), Re[0]);
    if (Re.size() != phi.size())
        throw UsageError("denseBed drag: --Re needs one value or one per --phi value (" + std::to_string(phi.size()) + ")");
    const double d = args.number("diameter", 1.5e-3);
    const double y = args.number("y", 1.0);
    const double rhoG = args.number("gas-density", closures::airDensity);
    const double muG = args.number("gas-viscosity", closures::airViscosity);

    Table t({"model", "phi", "Re", "F", "beta[kg/m^3/s]"});
    for (const auto& law : laws) {
        for (size_t k = 0; k < phi.size(); ++k) {
            // Slip velocity that gives the requested Re with the particle's own diameter.
            const double slip = Re[k] * muG / ((1.0 - phi[k]) * rhoG * d);
            const auto s = dg::DragState::polydisperse(phi[k], phi[k], slip, d, d / y, rhoG, muG);
            const auto r = law.evaluate(s);
            t.addRow({law.name, fmt(phi[k]), fmt(Re[k]), fmt(r.F), fmt(r.beta)});
        }
    }
    t.print(csv);
    return 0;
}

}  // namespace denseBed::cli
