// inertc-sim: the deck simulator.
#include <cstdio>

int main() {
  std::fputs("inertc-sim: not yet built (see the foundation issue)\n", stderr);
  return 64;
}
