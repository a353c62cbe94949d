// dampsel: choose a passive shock absorber with an impedance-controlled
// active suspension.
#include <iostream>
#include <string>
#include <vector>

#include "cli/app.h"

int main(int argc, char** argv) {
  return dampsel::cli::Main(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
