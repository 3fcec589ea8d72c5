#pragma once
// A replica (docs/protocol.md "Replicas", paper section III): the system copied
// at t_c = t_s + Delta after a slip and evolved with the spring end frozen.
//
//  1. From the checkpoint a driven run wrote at the end t_s of slip k, keep
//     driving for Delta (bitwise the driven run's own trajectory), sampling
//     contacts over the last rattler.window before t_c (shortened to Delta
//     when Delta < W; the length used is recorded).
//  2. At t_c: V_d = 0 (the spring end stays where it is: stretch kept),
//     classify rattlers and backbone, multiply every rattler's velocity by Q,
//     write <prefix>.start.ckpt (a replica can be re-run from it alone).
//  3. Evolve to tau = t - t_s = tau_max, sampling every replica.sample_every
//     into logarithmic bins of tau (<prefix>.bins.tsv): K, K of rattlers and
//     of the backbone, the plate's kinetic energy, velocity and displacement,
//     the backbone's elastic energy U, sigma(U) over consecutive windows of
//     t_ave, the loss Delta K = K(tau + dtau) - K(tau), the rattler count,
//     and per quantity the number of samples behind it.
//  4. Re-classify at the end of every window W (each sample used once; the K
//     split uses the latest completed classification, so it is causal) and
//     write each classification's count and its change from the previous one
//     (<prefix>.rattlers.tsv).
//  5. Watch the plate with the driven run's slip detector: a replica that
//     slips is reported as such (its K(tau) is not a relaxation curve).
//  6. At the end, measure each rattler's cage (its free volume with the
//     backbone and plates held, observe/cages.hpp); the JSON's "cages".
//  7. Every replica.checkpoint_every, write <prefix>.latest.ckpt: the state
//     and everything the loop has accumulated (bins, contact window, detector,
//     byte counts of the .partial outputs). Given that checkpoint, run_replica
//     resumes a killed replica and writes the uninterrupted one's outputs byte
//     for byte; a finished replica removes it (and writes its end state,
//     <prefix>.end.ckpt, with the last classification), an unstable one keeps it.
//  8. A stop request (SIGINT, SIGTERM: protocol/stop.hpp) ends the loop after
//     the step under way: a rolling checkpoint there, the outputs left as
//     .partial files and no summary, so that running it again (from
//     <prefix>.latest.ckpt, or the campaign again) resumes bitwise;
//     `interrupted` says so.
#include <functional>
#include <string>
#include <vector>

#include "granref/core/params.hpp"
#include "granref/observe/rattlers.hpp"
#include "granref/observe/slip_detector.hpp"

namespace granref {

struct ReplicaReport {
  Slip slip;
  double t_s = 0.0, t_c = 0.0, delta = 0.0, Q = 1.0;
  double classification_window = 0.0;  // length of the window behind the classification at t_c
  int window_samples = 0;
  RattlerStats at_start;
  double K_before_rescale = 0.0, K_after_rescale = 0.0;
  int n_classifications = 0;
  double mean_rattler_fraction = 0.0, mean_jaccard = 1.0, min_jaccard = 1.0;
  double end_rattler_fraction = 0.0;   // of the last classification
  double end_K_share = 0.0;            // share of K carried by the rattlers of the last classification
  double plate_V_start = 0.0;          // top-plate VX at t_c
  double plate_max_displacement = 0.0; // max |X - X(t_c)|
  double plate_dX_first_half = 0.0, plate_dX_second_half = 0.0;  // |X(mid) - X(t_c)|, |X(end) - X(mid)|
  double plate_mean_speed_first_quarter = 0.0, plate_mean_speed_last_quarter = 0.0;
  // A replica whose plate slips again (delayed failure: the frozen spring
  // still loads a pile near yield) is no aging curve; the same detector as
  // the driven run's finds such slips.
  std::vector<Slip> slips_during;
  // The cages of the last classification's rattlers at the end (observe/cages.hpp).
  int cages_closed = 0, cages_open = 0;
  double cage_free_volume_median = 0.0;  // NaN without a closed cage
  double K_end = 0.0;
  double tau_end = 0.0;
  long long steps = 0;
  double wall_seconds = 0.0;
  double wall_seconds_per_decade = 0.0;
  std::string error;
  bool interrupted = false;  // by a stop request: resumable from files[0], nothing else written
  std::vector<std::string> files;
};

// The replica's settings come from P.replica, P.rattler and P.output; the
// physics (scene, contact, integrate) from the checkpoint, which is a driven
// run's slip checkpoint, a replica's start checkpoint, or a replica's rolling
// checkpoint (resumed with the settings it was started with; only P.output is
// taken from P).
// Throws CheckpointError / CaseError for unusable input.
ReplicaReport run_replica(const std::string& checkpoint, const Params& P,
                          const std::function<void(double tau, double tau_max)>& progress = {});

}  // namespace granref
