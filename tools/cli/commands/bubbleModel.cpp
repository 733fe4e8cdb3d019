// denseBed bubble-model: detachment time and diameter of the approximate bubble-formation models
// (thesis Ch4 §4.2, models.md §5): Case 1 Harrison-Leung, Case 2 Zenz, Case 3 Caram-Hsu reading.
#include <iostream>
#include <string>
#include <vector>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/closures/bubbles/ApproximateBubbleModels.h"
#include "denseBed/closures/core/ClosureError.h"

namespace denseBed::cli {

namespace {

namespace bb = closures::bubbles;

const char* help =
    "usage: denseBed bubble-model [options]\n"
    "\n"
    "A cylindrical bubble grows at a slot orifice of a pseudo-2D bed (thesis Eqs. 4.1/4.2) until its\n"
    "centre height S equals its radius R_b: detachment time t_det and diameter D_det = 2 R_b, by RK4.\n"
    "Q = U_o w delta. Defaults: the 2 mm small bed of Ch4 (models.md §5.2).\n"
    "  HarrisonLeung  Case 1, U_ex = 0 (analytic t_det = (4C_o/g)^(2/3) (Q/(pi delta))^(1/3))\n"
    "  Zenz           Case 2, U_ex = U_mf (R_b saturates at Q/(2 pi delta U_mf))\n"
    "  CaramHsu       Case 3, the models.md §5.3 reading; it does NOT reproduce thesis Table 4.7\n"
    "\n"
    "options:\n"
    "  --model name     HarrisonLeung, Zenz, CaramHsu (or Case1/2/3), or 'all' (default all)\n"
    "  --Uo u[,u2,..]   injection velocity(ies) U_o [m/s] (default 10,15,20)\n"
    "  --width w        orifice width w_or [m] (default 0.014)\n"
    "  --depth d        bed depth delta [m] (default 0.015; 0.010/0.018 for the 1/3 mm beds)\n"
    "  --umf u          U_mf [m/s], exchange velocity of Cases 2/3 (default 1.07; 0.58/1.40 for 1/3 mm)\n"
    "  --Co c           virtual-mass coefficient C_o [-] (default 1)\n"
    "  --g g            gravity [m/s^2] (default 9.81)\n"
    "  --background b   'keep' (default): Q = U_o w delta; 'subtract': Q = (U_o - U_mf) w delta\n"
    "  --dt h           RK4 time step [s] (default 1e-4)\n"
    "  --tmax t         give up when no detachment by then [s] (default 2)\n"
    "  --csv            CSV instead of an aligned table\n";

}  // namespace

int bubbleModelCommand(int argc, char** argv) {
    CliArgs args("bubble-model", argc, argv, {"csv", "help"});
    if (args.flag("help")) {
        std::cout << help;
        return 0;
    }
    args.rejectUnknown({"model", "Uo", "width", "depth", "umf", "Co", "g", "background", "dt", "tmax"});

    const std::string name = args.word("model", "all");
    std::vector<bb::BubbleModel> models;
    if (name == "all") {
        models = bb::allBubbleModels();
    } else {
        try {
            models.push_back(bb::bubbleModelFromName(name));
        } catch (const ClosureError&) {
            throw UsageError("denseBed bubble-model: unknown --model '" + name +
                             "' (valid: HarrisonLeung, Zenz, CaramHsu, Case1, Case2, Case3, all)");
        }
    }
    const std::string background = args.word("background", "keep");
    if (background != "keep" && background != "subtract")
        throw UsageError("denseBed bubble-model: --background expects 'keep' or 'subtract', got '" +
                         background + "'");

    bb::BubbleInputs in;
    in.orificeWidth = args.number("width", 0.014);
    in.bedDepth = args.number("depth", 0.015);
    in.minFluidizationVelocity = args.number("umf", 1.07);
    in.virtualMassCoefficient = args.number("Co", 1.0);
    in.gravity = args.number("g", closures::standardGravity);
    in.subtractBackgroundFlow = background == "subtract";
    in.timeStep = args.number("dt", 1.0e-4);
    in.maxTime = args.number("tmax", 2.0);
    const std::vector<double> velocities = args.numbers("Uo", {10.0, 15.0, 20.0});

    const char* caseOf[] = {"1", "2", "3"};
    Table t({"model", "case", "U_o[m/s]", "Q[m^3/s]", "t_det[s]", "D_det[m]"});
    bool caram = false;
    for (bb::BubbleModel m : models) {
        for (double uo : velocities) {
            in.injectionVelocity = uo;
            const bb::BubbleDetachment d = bb::bubbleDetachment(m, in);
            t.addRow({bb::bubbleModelName(m), caseOf[static_cast<int>(m)], fmt(uo), fmt(bb::injectionFlowRate(in), 4),
                      fmt(d.time), fmt(d.diameter)});
        }
        caram = caram || m == bb::BubbleModel::CaramHsu;
    }
    t.print(args.flag("csv"));
    if (caram && !args.flag("csv"))
        std::cout << "\nCaramHsu: reading of models.md §5.3 (U_ex = U_mf[1 + (R R'' + R'^2)/(g R)], "
                     "R_b(0) = w/2);\nit does not reproduce thesis Table 4.7 (0.19-0.26 s). See docs/models/bubbles.md.\n";
    return 0;
}

}  // namespace denseBed::cli
