// Play-slip traction model (thesis 3.1, eqs 3.1-3.7): the slip of a pushbelt variator in
// micro-slip follows from the play between its blocks. The play collects where the blocks carry no
// compression, in the inactive arc at the entry of the pulley whose incoming strand is free of
// compression (the primary when it pushes the blocks, Tp >= T0; thesis fig 3.5). Blocks enter that
// arc at the sheave's speed with gaps and leave it closed up, so the strand they push runs slower:
//   total play      delta_t = delta_o + dL                                (3.4)
//   belt stretch    dL = (1/AE) * (integral of S ds over the whole loop)  (bands under tension)
//   slip            nu = delta_t / (alpha R)                              (3.5-3.7)
// with alpha the gap arc and R its radius. Counting blocks exactly (alpha R / (d_e + delta_m) of them
// share delta_t) gives 3.7 with no approximation. When the gap arc is on the secondary the primary
// runs slower than the belt and nu = -delta_t / (alpha Rs - delta_t). Fewer than one block in the
// gap arc means gross (macro) slip: the model has no answer there.
// The traction coefficient is mu_eff = Tp cos(beta) / (2 min(Fp, Fs) Rp) (3.1).
#pragma once

#include <optional>
#include <string>

#include "belt/belt_force_integration.hpp"
#include "pulleys/variator_geometry.hpp"

namespace pushbelt {

struct PlaySlipParams {
  double initial_play = 0;     // delta_o: play of the belt without tension [m]
  double ring_stiffness = 0;   // AE of the band packs together [N]
  double block_thickness = 0;  // d_e [m]
};

struct PlaySlipPoint {
  double belt_lengthening = 0;  // dL [m]
  double total_play = 0;        // delta_t [m]
  double gap_arc = 0;           // alpha [rad]
  bool gap_on_primary = true;
  double slip = 0;              // nu = 1 - ws Rs / (wp Rp) (3.3)
  double traction = 0;          // mu_eff (3.1)
};

// Traction coefficient of eq 3.1.
double traction_coefficient(const VariatorForces& f, double wedge_angle);

// Lengthening of the bands under the tension of `f` [m]: the arcs of `f` plus the two strands.
double belt_lengthening(const VariatorForces& f, const BeltPath& path, double center_distance, double ring_stiffness);

// Slip and traction at the force state `f`; nullopt with `why` set in macro-slip.
std::optional<PlaySlipPoint> play_slip(const PlaySlipParams& p, const BeltPath& path, double center_distance,
                                       double wedge_angle, const VariatorForces& f, std::string* why = nullptr);

}  // namespace pushbelt
