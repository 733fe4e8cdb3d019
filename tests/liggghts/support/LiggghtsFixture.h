#pragma once
// A LIGGGHTS instance with denseBed's styles, for GoogleTest: commands in, atom data out (serial).
#include <gtest/gtest.h>

#include <mpi.h>

#include <string>
#include <vector>

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "registerStyles.h"
#include "update.h"

namespace denseBed::test {

class LiggghtsFixture : public ::testing::Test {
protected:
    void SetUp() override {
        int initialized = 0;
        MPI_Initialized(&initialized);
        if (!initialized) MPI_Init(nullptr, nullptr);
        const char* argv[] = {"liggghts", "-log", "none", "-screen", "none"};
        lmp = new LAMMPS_NS::LAMMPS(5, const_cast<char**>(argv), MPI_COMM_SELF);
        denseBed::liggghts::registerStyles(lmp);
    }
    void TearDown() override { delete lmp; }

    void cmd(const std::string& line) { lmp->input->one(line.c_str()); }
    void cmds(const std::vector<std::string>& lines) {
        for (const auto& l : lines) cmd(l);
    }
    // Index of the atom with tag `tag` (atom_modify map array).
    int local(int tag) const { return lmp->atom->map(tag); }
    double* x(int tag) const { return lmp->atom->x[local(tag)]; }
    double* v(int tag) const { return lmp->atom->v[local(tag)]; }
    double* omega(int tag) const { return lmp->atom->omega[local(tag)]; }
    double radius(int tag) const { return lmp->atom->radius[local(tag)]; }
    double mass(int tag) const { return lmp->atom->rmass[local(tag)]; }

    // A granular box in SI units with the thesis material on every type pair.
    void granularBox(double half, int ntypes, double kn, double en, double et, double mu, double dt,
                     const char* boundary = "f f f") {
        cmds({"atom_style granular", "atom_modify map array", std::string("boundary ") + boundary, "newton off",
              "communicate single vel yes", "units si",
              "region box block " + num(-half) + " " + num(half) + " " + num(-half) + " " + num(half) + " " +
                  num(-half) + " " + num(half) + " units box",
              "create_box " + std::to_string(ntypes) + " box", "neighbor 0.0005 bin", "neigh_modify delay 0"});
        const int pairs = ntypes * ntypes;
        auto table = [&](const char* id, const char* name, double value) {
            std::string line = std::string("fix ") + id + " all property/global " + name + " peratomtypepair " +
                               std::to_string(ntypes);
            for (int k = 0; k < pairs; ++k) line += " " + num(value);
            cmd(line);
        };
        table("m1", "kn", kn);
        table("m2", "coefficientRestitution", en);
        table("m3", "coefficientRestitutionTangential", et);
        table("m4", "coefficientFriction", mu);
        cmds({"pair_style gran/springdashpot", "pair_coeff * *", "timestep " + num(dt)});
    }

    void addSphere(int type, double px, double py, double pz, double d, double rho, double vx, double vy,
                   double vz) {
        cmd("create_atoms " + std::to_string(type) + " single " + num(px) + " " + num(py) + " " + num(pz) +
            " units box");
        const std::string tag = std::to_string(lmp->atom->natoms);
        cmd("set atom " + tag + " diameter " + num(d) + " density " + num(rho) + " vx " + num(vx) + " vy " +
            num(vy) + " vz " + num(vz));
    }

    static std::string num(double v) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return buf;
    }

    LAMMPS_NS::LAMMPS* lmp = nullptr;
};

}  // namespace denseBed::test
