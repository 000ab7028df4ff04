// The self-test's blind spot for crosstalk from the summed drive (PHYSICS.md section 4, docs/self-test.md): with
// crosstalk e = k (R + P) of the summed drive, the injector's own phase P enters e. Over a sweep its code wraps
// many times, and the loop (time constant tau / |k|) sees about its mean <P>: the band the self-test reads moves by
// -k <P> / K_s. A unipolar injector DAC (code j in [0, 2^N): <P> = pi) moves it by -pi k / K_s, half the bipolar
// half width; an offset-binary one ([-pi, pi): <P> = 0) leaves it centred.
#pragma once

#include <string>

#include "foglab/config/gyro_config.hpp"

namespace foglab {

// The warning `deadband --method injected` gives for crosstalk from the drive with a unipolar injector DAC, with the
// expected centre shift where the model has a slope k (linear, or a circuit's equivalent); "" otherwise.
std::string drive_injector_warning(const GyroConfig& config);

}  // namespace foglab
