#pragma once
// Soft-sphere linear spring-dashpot with a Coulomb slider: the derived parameters of thesis Table 2.1
// (Cundall & Strack 1979 in the form of van der Hoef et al. 2006; models.md §2.4, §2.6).
// A wall is a partner of infinite mass: use reducedMassWithWall.

#include <cmath>

namespace denseBed::closures::contact {

// T1-5: m_ab = (1/m_a + 1/m_b)^-1.
double reducedMass(double massA, double massB);
// Wall as partner: m_b -> inf, so m_ab = m_a (models.md §2.5).
double reducedMassWithWall(double massA);

// T1-3: eta_n = -2 ln(e_n) sqrt(m_ab k_n) / sqrt(pi^2 + ln^2 e_n); 2 sqrt(m_ab k_n) if e_n = 0 [kg/s].
double normalDamping(double normalRestitution, double normalStiffness, double reducedMass);
// T1-4: eta_t = -2 ln(e_t) sqrt(2/7 m_ab k_t) / sqrt(pi^2 + ln^2 e_t); 2 sqrt(2/7 m_ab k_t) if e_t = 0 [kg/s].
double tangentialDamping(double tangentialRestitution, double tangentialStiffness, double reducedMass);
// T1-11: k_t = (2/7) k_n (pi^2 + ln^2 e_t)/(pi^2 + ln^2 e_n): equal normal and tangential periods [N/m].
double tangentialStiffness(double normalStiffness, double normalRestitution, double tangentialRestitution);
// T1-12 with T1-14 (B_2 = 1/m_ab): t_n = sqrt((pi^2 + ln^2 e_n) m_ab / k_n) [s].
double normalContactTime(double normalStiffness, double normalRestitution, double reducedMass);
// T1-13 with T1-14 (B_1 = 7/(2 m_ab)): t_t = sqrt((pi^2 + ln^2 e_t) 2 m_ab / (7 k_t)) [s].
double tangentialContactTime(double tangentialStiffness, double tangentialRestitution, double reducedMass);
// DEM step resolving a contact in `stepsPerContact` steps. The thesis used t_c/17 to t_c/50; the
// default 20 follows models.md §2.6 ("Delta t_DEM <= t_c,n/20").
double recommendedTimeStep(double contactTime, double stepsPerContact = 20.0);
// Largest overlap of a head-on collision at approach speed v: v sqrt(m_ab/k_n) exp(...) bound, taken
// as the undamped amplitude v sqrt(m_ab/k_n) (an upper bound for e_n <= 1) [m].
double maximumOverlap(double normalStiffness, double reducedMass, double approachSpeed);

// T1-16 / T1-17: tangential force on a (the contact's first partner) from the tangential spring, dashpot
// and Coulomb slider. deltaT is the tangential displacement, already advanced by v_t dt and kept in the
// tangent plane; vt the tangential contact-point velocity. Sticking: F_t = -k_t delta_t - eta_t v_t. Sliding
// (|F_t| > mu |F_n|): F_t = -mu |F_n| t along the sliding velocity, and delta_t is reset so that
// k_t |delta_t| = mu |F_n| (models.md §2.4 notes). Returns true when sliding.
inline bool tangentialForce(double deltaT[3], const double vt[3], double kt, double etaT, double mu,
                            double normalForce, double ft[3]) {
    double ft2 = 0.0;
    for (int d = 0; d < 3; ++d) {
        ft[d] = -kt * deltaT[d] - etaT * vt[d];
        ft2 += ft[d] * ft[d];
    }
    const double ftMag = std::sqrt(ft2), coulomb = mu * std::fabs(normalForce);
    if (ftMag <= coulomb) return false;
    const double vtMag = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    double t[3];
    for (int d = 0; d < 3; ++d) t[d] = vtMag > 0.0 ? vt[d] / vtMag : -ft[d] / ftMag;
    for (int d = 0; d < 3; ++d) {
        ft[d] = -coulomb * t[d];
        deltaT[d] = coulomb / kt * t[d];
    }
    return true;
}

// Everything the DEM needs for one pair (or particle-wall) of materials, derived once.
struct SpringDashpotParameters {
    double normalStiffness;       // k_n [N/m]
    double tangentialStiffness;   // k_t [N/m], T1-11
    double normalDamping;         // eta_n [kg/s], T1-3
    double tangentialDamping;     // eta_t [kg/s], T1-4
    double friction;              // mu_f [-], Coulomb limit T1-16/17
    double normalContactTime;     // [s], T1-12
    double tangentialContactTime; // [s], T1-13
};

// k_n, e_n, e_t, mu_f and the reduced mass of the pair -> all derived parameters.
SpringDashpotParameters springDashpot(double normalStiffness, double normalRestitution,
                                      double tangentialRestitution, double friction, double reducedMass);

}  // namespace denseBed::closures::contact
