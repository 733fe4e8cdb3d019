#pragma once
// The denseBed subcommands. Each takes the arguments after its name and returns the exit status.
namespace denseBed::cli {
int umfCommand(int argc, char** argv);
int contactCommand(int argc, char** argv);
int dragCommand(int argc, char** argv);
int bubbleModelCommand(int argc, char** argv);
int analyseCommand(int argc, char** argv);  // tools/analysis (docs/analysis.md)
}  // namespace denseBed::cli
