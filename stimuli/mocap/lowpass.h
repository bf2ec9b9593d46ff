#pragma once
// Zero-lag low-pass filtering of marker trajectories, as the motion-capture field does
// it (Winter, Biomechanics and Motor Control of Human Movement, ch. 2): a Butterworth
// filter run forward and then backward over each coordinate of each marker, so that the
// phase shifts cancel. Each pass has `order` poles at `cutoff_hz`; the two passes
// together are of twice the order and attenuate the cutoff frequency by 6 dB. The ends
// are padded by odd reflection and the filter starts in its steady state, so a take
// keeps its neutral start. Missing samples (gaps left unfilled) split a trajectory into
// pieces filtered on their own.

#include "stimuli/mocap/marker_sequence.h"

namespace facestudy::mocap {

struct LowpassOptions {
  double cutoff_hz = 0;  // 0: no filtering
  int order = 2;         // per pass, even (cascaded second-order sections): 2, 4, 6 or 8
};

// A cascade of second-order sections (direct form II transposed), b0 b1 b2 a1 a2 each.
struct Biquad {
  double b0, b1, b2, a1, a2;
};
// The digital Butterworth low-pass of `order` (even) and `cutoff_hz` at `rate_hz`, by the
// bilinear transform with pre-warping. Unity gain at 0 Hz.
std::vector<Biquad> ButterworthLowpass(int order, double cutoff_hz, double rate_hz);

// Forward-backward filtering of `x` in place (any length; under 2 samples: unchanged).
void FilterForwardBackward(const std::vector<Biquad>& sections, std::vector<double>& x);

// Filters every coordinate of every marker of `seq` in place. Throws
// InputError(OptionField("lowpass_hz")) for a cutoff at or above half the sampling rate or an order
// that is not 2, 4, 6 or 8.
void LowpassMarkers(MarkerSequence& seq, const LowpassOptions& options);

}  // namespace facestudy::mocap
