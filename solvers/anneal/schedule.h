// Cooling schedules of the annealing solver, as functions of how far a cycle has gone, and the
// generating distribution that sets how far a move may reach at a given temperature.
#pragma once

#include <holdfast/name_table.h>

#include <string>

namespace holdfast {

enum class Cooling {
  geometric,  // T = T0 r^g: the same factor at every move (Kirkpatrick)
  ingber,     // T = T0 exp(-c k^(1/D)): very fast annealing (Ingber's VFSR, as GraspIt!'s SimAnn)
};
const NameTable<Cooling>& cooling_names();
std::string to_string(Cooling cooling);

// The temperature, as a fraction of the initial one, after the fraction `progress` (0 to 1) of
// a cycle. Both schedules end the cycle at `final_ratio`: geometric falls by the same factor at
// every step, r^progress; Ingber's T0 exp(-c k^(1/D)) over K steps, with c chosen so that step K
// is at r, is r^(progress^(1/D)): a steep fall first, then a long cold tail, steeper for larger
// `dimensions` (D; D = 1 is geometric).
double temperature_fraction(Cooling cooling, double progress, double final_ratio, int dimensions);

// A step length, as a fraction of the largest, drawn from Ingber's generating distribution at
// the normalised temperature `tau` (0 < tau <= 1) from `u` uniform in [0, 1):
// tau ((1 + 1/tau)^u - 1). Spread over [0, 1) at tau = 1 (as 2^u - 1); as tau falls most steps
// shrink towards tau while a heavy tail still reaches far.
double ingber_step(double tau, double u);

}  // namespace holdfast
