// denseBed: the closures of the toolkit as tables, for checking numbers by hand.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "CliArgs.h"
#include "commands/Commands.h"
#include "denseBed/closures/core/ClosureError.h"

namespace {

const char* usage =
    "usage: denseBed <command> [options]\n"
    "\n"
    "commands:\n"
    "  umf            minimum fluidization velocity (Ergun; Cheung / Obata mixing rules; --table6.2)\n"
    "  contact        spring-dashpot parameters of Table 2.1: damping, k_t, contact times, DEM step\n"
    "  drag           dimensionless drag F and exchange coefficient beta of every drag law\n"
    "  bubble-model   approximate bubble-formation models (Cases 1-3), detachment time and diameter\n"
    "  analyse        analysis toolkit: heights, segregation, temperature, bubbles, spectrum, dia, render\n"
    "\n"
    "Every command takes --help, prints a table for people by default, and CSV with --csv.\n";

}  // namespace

int main(int argc, char** argv) {
    using namespace denseBed::cli;
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::cout << usage;
        return argc < 2 ? 1 : 0;
    }
    const std::string command = argv[1];
    try {
        if (command == "umf") return umfCommand(argc - 2, argv + 2);
        if (command == "contact") return contactCommand(argc - 2, argv + 2);
        if (command == "drag") return dragCommand(argc - 2, argv + 2);
        if (command == "bubble-model") return bubbleModelCommand(argc - 2, argv + 2);
        if (command == "analyse") return analyseCommand(argc - 2, argv + 2);
        std::cerr << "denseBed: unknown command '" << command
                  << "' (valid: umf, contact, drag, bubble-model, analyse)\n";
        return 2;
    } catch (const UsageError& e) {
        std::cerr << e.what() << '\n';
        return 2;
    } catch (const denseBed::ClosureError& e) {
        std::cerr << "denseBed " << command << ": " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "denseBed " << command << ": " << e.what() << '\n';
        return 1;
    }
}
