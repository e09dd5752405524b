#include "view_bench.hpp"

#include <cstdio>

namespace areal::view {

int run_bench(const std::string&, const std::vector<std::string>&) {
    std::fprintf(stderr, "areal-view: --bench is not implemented yet\n");
    return 1;
}

}  // namespace areal::view
