// libFuzzer target: any bytes given to the scenario parser either parse into
// a scenario or are refused with a ScenarioError; nothing else may happen
// (no crash, no other exception, no sanitizer report, no hang).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scenarios/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // Large models are valid but slow to build; the parser's paths are the
    // same for a small one.
    const gfem::Scenario s = gfem::parse_scenario(text, "fuzz.toml", gfem::ScenarioLimits{20'000});
    (void)gfem::estimated_memory_bytes(s);
  } catch (const gfem::ScenarioError&) {
    // Refused with a located message: the expected outcome for bad input.
  }
  return 0;
}
