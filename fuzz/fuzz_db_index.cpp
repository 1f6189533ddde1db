// libFuzzer target: see fuzz_readers.hpp (dmptk_fuzz::db_index) and fuzz/README.md.
#include "fuzz_readers.hpp"

#include <cstddef>
#include <cstdint>

DMPTK_FUZZ_TARGET(db_index)
