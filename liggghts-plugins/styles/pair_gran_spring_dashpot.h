#pragma once
// pair_style gran/springdashpot: the thesis contact law (Olaofe 2013, Table 2.1): linear spring-dashpot
// normal force, tangential spring with history and dashpot, Coulomb slider, torque. Every derived
// parameter (eta_n, eta_t, k_t) comes from closures::contact, per type pair, once in init.
//
//   pair_style gran/springdashpot
//   pair_coeff * *
//   fix m1 all property/global kn peratomtypepair 1 9000
//   fix m2 all property/global coefficientRestitution peratomtypepair 1 0.97
//   fix m3 all property/global coefficientRestitutionTangential peratomtypepair 1 0.33
//   fix m4 all property/global coefficientFriction peratomtypepair 1 0.1
//
// Contact history: three values per contact (the tangential displacement delta_t), kept by LIGGGHTS'
// own fix contacthistory through PairGran, so it survives neighbour rebuilds, migration and restarts.
// LIGGGHTS 3.8's FixContactHistory::init finds its pair by the exact style name "gran"; between
// init_style and init_list (which bracket Modify::init) the style therefore answers to "gran".
#include "denseBed/closures/contact/SpringDashpot.h"
// LIGGGHTS headers after the closures (pointers.h defines MIN/MAX).
#include "pair_gran.h"

namespace LAMMPS_NS {

class PairGranSpringDashpot : public PairGran {
public:
    explicit PairGranSpringDashpot(LAMMPS* lmp);
    ~PairGranSpringDashpot() override;

    void settings(int narg, char** arg) override;
    void init_style() override;
    void init_list(int id, NeighList* list) override;
    void init_granular() override;
    bool contact_match(const std::string, const std::string) override { return false; }
    int64_t hashcode() override { return 0x64656e7365426564LL; }  // "denseBed"
    double stressStrainExponent() override { return 1.0; }        // linear spring

    // Per type pair (1-based), for the wall fix and tests.
    const denseBed::closures::contact::SpringDashpotParameters& pairParameters(int itype, int jtype) const;

protected:
    void compute_force(int eflag, int vflag, int addflag) override;

private:
    void readMaterial();
    void freeMaterial();

    char* ownStyleName_ = nullptr;  // force->pair_style while it answers to "gran"
    int historyOffset_ = 0;
    int ntypes_ = 0;
    // Derived once per type pair: k_n, k_t, mu and the dampings per sqrt(kg) (eta ~ sqrt(m_ab)).
    double** kn_ = nullptr;
    double** kt_ = nullptr;
    double** friction_ = nullptr;
    double** dampNormalPerRootMass_ = nullptr;
    double** dampTangentialPerRootMass_ = nullptr;
    denseBed::closures::contact::SpringDashpotParameters** unitMassParameters_ = nullptr;
};

}  // namespace LAMMPS_NS
