// denseBed umf: minimum fluidization velocity of one species (Ergun) or a mixture (Cheung; geometric
// mean for three or more species), and the thesis mixtures of Table 6.2.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/closures/fluidization/MinimumFluidization.h"

namespace denseBed::cli {

namespace {

namespace fl = closures::fluidization;

const char* help =
    "usage: denseBed umf [options]\n"
    "\n"
    "Minimum fluidization velocity from Ergun (1952) at eps_mf; mixtures by Cheung et al. (1974) for two\n"
    "species and the fraction-weighted geometric mean (Obata, as reconstructed) for three or more.\n"
    "Without --diameter: U_mf of 1.0 ... 3.5 mm glass (2526 kg/m^3).\n"
    "\n"
    "options:\n"
    "  --diameter d1[,d2,...]   particle diameters [m]\n"
    "  --density r1[,r2,...]    particle densities [kg/m^3] (one value for all; default 2526)\n"
    "  --fraction x1[,x2,...]   mass fractions of the species, summing to 1 (mixtures)\n"
    "  --gas-density r          gas density [kg/m^3] (default 1.2)\n"
    "  --gas-viscosity mu       gas viscosity [Pa s] (default 1.8e-5)\n"
    "  --voidage e              voidage at minimum fluidization eps_mf (default 0.40)\n"
    "  --sphericity s           sphericity (default 1)\n"
    "  --table6.2               the mixtures of thesis Table 6.2: measured and predicted U_mf\n"
    "  --csv                    CSV instead of an aligned table\n";

struct Species {
    const char* label;
    double diameter, density;
};
struct Mixture {
    const char* name;
    std::vector<Species> species;
    std::vector<double> massFractions;
    double measured;
    const char* thesisPredicted;
};

// Thesis Table 6.2 compositions with the Table 6.1 densities (cases.md §2, §7.2).
std::vector<Mixture> table62() {
    const Species green15{"1.5 mm green", 1.5e-3, 2525}, red15{"1.5 mm red", 1.5e-3, 2620},
        blue25{"2.5 mm blue", 2.5e-3, 2530}, red25{"2.5 mm red", 2.5e-3, 2575},
        green35{"3.5 mm green", 3.5e-3, 2510};
    return {{"I", {green15, blue25}, {0.50, 0.50}, 0.91, "0.92"},
            {"II", {green15, blue25}, {0.25, 0.75}, 1.03, "1.04"},
            {"III", {green15, blue25}, {0.75, 0.25}, 0.87, "0.86"},
            {"IV", {red25, green35}, {0.50, 0.50}, 1.41, "1.30"},
            {"V", {red25, green35}, {0.25, 0.75}, 1.51, "1.39"},
            {"VI", {red15, blue25, green35}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, 1.02, "1.17"}};
}

// Ergun for each species, then the mixing rule that fits the number of species.
double mixtureUmf(const std::vector<double>& d, const std::vector<double>& rho, const std::vector<double>& x,
                  const fl::ErgunUmfInput& base, std::string& rule) {
    std::vector<double> umf;
    for (size_t i = 0; i < d.size(); ++i) {
        fl::ErgunUmfInput in = base;
        in.diameter = d[i];
        in.particleDensity = rho[i];
        umf.push_back(fl::ergunMinimumFluidizationVelocity(in));
    }
    if (umf.size() == 1) {
        rule = "Ergun";
        return umf[0];
    }
    if (umf.size() == 2) {
        rule = "Ergun + Cheung";
        if (std::abs(x[0] + x[1] - 1.0) > 1e-6)
            throw UsageError("denseBed umf: --fraction values must sum to 1, got " + fmt(x[0] + x[1]));
        const bool firstSmall = d[0] <= d[1];
        return fl::cheungMixtureUmf(umf[firstSmall ? 0 : 1], umf[firstSmall ? 1 : 0], x[firstSmall ? 1 : 0]);
    }
    rule = "Ergun + geometric mean (Obata, reconstructed)";
    return fl::geometricMeanMixtureUmf(umf.data(), x.data(), umf.size());
}

}  // namespace

int umfCommand(int argc, char** argv) {
    CliArgs args("umf", argc, argv, {"csv", "help", "table6.2"});
    if (args.flag("help")) {
        std::cout << help;
        return 0;
    }
    args.rejectUnknown({"diameter", "density", "fraction", "gas-density", "gas-viscosity", "voidage", "sphericity"});
    fl::ErgunUmfInput base{1e-3, 2526};
    base.gasDensity = args.number("gas-density", base.gasDensity);
    base.gasViscosity = args.number("gas-viscosity", base.gasViscosity);
    base.voidageAtUmf = args.number("voidage", base.voidageAtUmf);
    base.sphericity = args.number("sphericity", base.sphericity);
    const bool csv = args.flag("csv");

    if (args.flag("table6.2")) {
        Table t({"case", "composition", "Umf_measured[m/s]", "Umf_thesis_predicted[m/s]", "Umf_denseBed[m/s]", "rule"});
        for (const auto& m : table62()) {
            std::vector<double> d, rho;
            std::string composition;
            for (size_t i = 0; i < m.species.size(); ++i) {
                d.push_back(m.species[i].diameter);
                rho.push_back(m.species[i].density);
                composition += (i ? " + " : "") + fmt(100 * m.massFractions[i], 3) + "% " + m.species[i].label;
            }
            std::string rule;
            const double umf = mixtureUmf(d, rho, m.massFractions, base, rule);
            t.addRow({m.name, composition, fmt(m.measured, 3), m.thesisPredicted, fmt(umf, 4), rule});
        }
        if (!csv)
            std::cout << "Minimum fluidization of the thesis mixtures (Olaofe 2013, Table 6.2; densities of Table 6.1)\n"
                         "Ergun with eps_mf = " << base.voidageAtUmf << ", rho_g = " << base.gasDensity
                      << " kg/m^3, mu_g = " << base.gasViscosity << " Pa s\n\n";
        t.print(csv);
        return 0;
    }

    std::vector<double> d = args.numbers("diameter", {1.0e-3, 1.5e-3, 2.0e-3, 2.5e-3, 3.0e-3, 3.5e-3});
    std::vector<double> rho = args.numbers("density", {2526});
    if (rho.size() == 1) rho.assign(d.size(), rho[0]);
    if (rho.size() != d.size())
        throw UsageError("denseBed umf: --density needs one value or one per diameter (" +
                         std::to_string(d.size()) + "), got " + std::to_string(rho.size()));
    if (!args.has("diameter") || (d.size() == 1 && !args.has("fraction"))) {
        Table t({"diameter[m]", "density[kg/m^3]", "Ar", "Umf[m/s]"});
        for (size_t i = 0; i < d.size(); ++i) {
            fl::ErgunUmfInput in = base;
            in.diameter = d[i];
            in.particleDensity = rho[i];
            t.addRow({fmt(d[i]), fmt(rho[i]), fmt(fl::archimedesNumber(d[i], rho[i], in.gasDensity, in.gasViscosity)),
                      fmt(fl::ergunMinimumFluidizationVelocity(in), 4)});
        }
        t.print(csv);
        return 0;
    }
    const std::vector<double> x = args.numbers("fraction");
    if (x.size() != d.size())
        throw UsageError("denseBed umf: --fraction needs one mass fraction per diameter (" +
                         std::to_string(d.size()) + "), got " + std::to_string(x.size()));
    std::string rule;
    const double umf = mixtureUmf(d, rho, x, base, rule);
    Table t({"species", "rule", "Umf[m/s]"});
    t.addRow({std::to_string(d.size()), rule, fmt(umf, 4)});
    t.print(csv);
    return 0;
}

}  // namespace denseBed::cli
