// The tests' md5: the same function the conformance suite publishes its md5s with
// (cmodel/vectors/md5.h, RFC 1321; checked against the RFC's test suite in test_frozen).
#pragma once

#include "vectors/md5.h"

namespace famc::test {
using vectors::md5_hex;
}  // namespace famc::test
