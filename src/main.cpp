// inertc: the adjustment. Parses the command line and hands the deck to the library.
#include <cstdio>

int main() {
  std::fputs("inertc: not yet built (see the foundation issue)\n", stderr);
  return 64;
}
