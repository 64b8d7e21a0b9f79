// libFuzzer target: any bytes as an XML deck. Parsing and validating must either succeed or
// throw InputError (a message for the user); any other exception, a crash or a sanitizer report
// is a bug.

#include "fracsim/base/errors.hpp"
#include "fracsim/model/input_deck.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    auto deck = fracsim::readDeckText(xml, "fuzzed.xml");
    fracsim::validateDeck(*deck);
  } catch (const fracsim::InputError&) {
  }
  return 0;
}
