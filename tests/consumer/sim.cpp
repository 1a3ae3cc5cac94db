// The simulator component: find_package(travkit COMPONENTS sim) and
// travkit::sim put its headers on the include path.
#include <cstdio>

#include <travkit/sim/scene.hpp>
#include <travkit/sim/primitives.hpp>

int main() {
  travkit::sim::Scene scene;
  std::printf("consumer_sim: travkit::sim works (%zu primitives in an empty scene)\n", scene.size());
  return 0;
}
