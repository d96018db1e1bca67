// Profile limits of famc bitstream version 1: every size and range a decoder must support, in one place.
// A stream that declares anything outside them is rejected with StatusCode::profile_violation before
// any memory is sized from it. Hardware buffers are dimensioned from these numbers (docs/bitstream.md,
// "Profile"). The numbers are those of spec/profile.def (famc::profile::kMaxVertices, ...).
#pragma once

#include "spec/famc_profile.h"
