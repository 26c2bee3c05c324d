// conformance/Runner.cpp — conf_runner: renders the cases with conf_ours and conf_ref, compares
// them and writes the report. Placeholder until the comparing runner lands (next commit).
#include <cstdio>
int main() {
  std::fprintf(stderr, "conf_runner: not implemented yet\n");
  return 2;
}
