// What every fuzz target shares: the entry point libFuzzer (or replay_main.cpp) calls.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
