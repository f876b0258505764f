// tests/support/time.hpp — at(seconds): the TimeStamp tests write their schedules in.
#pragma once

#include <wolfpack/state/time_stamp.hpp>

namespace wolfpack::test {

inline TimeStamp at(double seconds) { return TimeStamp::fromSeconds(seconds); }

}  // namespace wolfpack::test
