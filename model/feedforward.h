// Feed-forward design rule of model-spec section 6.3 (used for the defaults and ff_autotune):
//   omega_d = 2 pi / heave_T, s = j omega_d,
//   R = [ks1 s/(ms s^2 + frs s + ks1 ks4)] [kp1/(mp s^2 + c_eq s + kp2)] P(s),
//   c_eq = (8/(3 pi)) frp heave_amp omega_d,  P(s) = (1 - a s + b s^2)/(1 + a s + b s^2),
//   ks3 = tan(-arg R)/omega_d,  ks2 = -1/(|R| sqrt(1 + (omega_d ks3)^2)).
// This makes the linearised chain x1 -> x5 exactly -1 at the design frequency.
#pragma once

#include "params.h"

namespace heavelab {

struct FeedForwardGains {
    double ks2 = 0;  // -
    double ks3 = 0;  // s
};

FeedForwardGains designFeedForward(const Params& p);

}  // namespace heavelab
