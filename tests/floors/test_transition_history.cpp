#include "travkit/floors/transition_history.hpp"

#include <catch2/catch.hpp>

using travkit::floors::TransitionHistory;
using Signal = TransitionHistory::Signal;

TEST_CASE("transition history: settled at the first sample in the band after the last one beyond two bands",
          "[floors][history]") {
  TransitionHistory h(16, 10.0);
  // A descent onto 0 Pa (band 1): 5 beyond two bands, 1.5 between one and
  // two, 0.5 in the band, then 1.8 (out of the band, inside two), 0.2.
  const double slow[] = {9.0, 5.0, 1.5, 0.5, 1.8, 0.2, -0.4};
  for (int k = 0; k < 7; ++k) h.push(k, slow[k], 100.0 + slow[k]);
  CHECK(h.size() == 7);
  CHECK(h.settled_at(Signal::kSlow, 0.0, 1.0, 6.0) == Approx(3.0));
  CHECK(h.settled_at(Signal::kFast, 100.0, 1.0, 6.0) == Approx(3.0));
  // Only entries up to t_last count: at t = 3 the last one is the first in the band.
  CHECK(h.settled_at(Signal::kSlow, 0.0, 1.0, 3.0) == Approx(3.0));
  CHECK_FALSE(h.settled_at(Signal::kSlow, 0.0, 1.0, 2.0).has_value());  // 1.5 is out of the band
  // A wider band: 5 is inside two bands of 3 but outside one, 1.5 inside.
  CHECK(h.settled_at(Signal::kSlow, 0.0, 3.0, 6.0) == Approx(2.0));
}

TEST_CASE("transition history: thins to its rate, and cannot tell once the settling reaches dropped entries",
          "[floors][history]") {
  TransitionHistory h(4, 2.0);
  h.push(0.0, 5.0, 0.0);
  h.push(0.25, 0.0, 0.0);  // closer than 0.5 s to the last kept: skipped
  CHECK(h.size() == 1);
  h.push(0.5, 0.0, 0.0);
  h.push(1.0, 0.0, 0.0);
  h.push(1.5, 0.0, 0.0);
  CHECK_FALSE(h.dropped());
  CHECK(h.settled_at(Signal::kSlow, 0.0, 1.0, 9.0) == Approx(0.5));  // 5 at t = 0 is beyond two bands
  h.push(2.0, 0.0, 0.0);                                             // the entry at t = 0 goes
  CHECK(h.dropped());
  CHECK(h.size() == 4);
  CHECK_FALSE(h.settled_at(Signal::kSlow, 0.0, 1.0, 9.0).has_value());
  h.push(2.5, 5.0, 0.0);
  h.push(3.0, 0.5, 0.0);
  CHECK(h.settled_at(Signal::kSlow, 0.0, 1.0, 9.0) == Approx(3.0));  // the excursion is kept: no doubt
  h.clear();
  CHECK(h.size() == 0);
  CHECK_FALSE(h.dropped());
}
