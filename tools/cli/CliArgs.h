#pragma once
// Command-line options of the denseBed CLI: "--key value" pairs and "--flag" switches, parsed once,
// with messages that name the option and what it expects.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace denseBed::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class CliArgs {
public:
    // flags: options that take no value (e.g. "csv", "help", "list").
    CliArgs(const std::string& command, int argc, char** argv, std::set<std::string> flags);

    bool flag(const std::string& name) const { return flags_.count(name) > 0; }
    bool has(const std::string& name) const { return values_.count(name) > 0; }
    double number(const std::string& name, double fallback) const;
    double number(const std::string& name) const;  // required
    std::vector<double> numbers(const std::string& name) const;  // comma-separated, required
    std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback) const;
    std::string word(const std::string& name, const std::string& fallback) const;

    // Rejects options the command does not know (call after reading them all).
    void rejectUnknown(const std::set<std::string>& known) const;

private:
    std::string command_;
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
};

// A table printed aligned for people, or as CSV with --csv.
class Table {
public:
    explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
    void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print(bool csv) const;

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

std::string fmt(double value, int significant = 6);

}  // namespace denseBed::cli
