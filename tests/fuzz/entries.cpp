#include "tests/fuzz/entries.h"

#include "cases/app/run.h"
#include "cases/input/case_reader.h"
#include "core/errors.h"
#include "core/world.h"

#include <cstdint>
#include <sstream>

namespace sb::fuzz {

namespace {

constexpr const char* kStateSource = "fuzz.state";

// A refusal the user can act on says what is wrong.
Outcome refused(const std::exception& e, std::string_view must_start_with = {}) {
  const std::string m = e.what();
  if (m.empty()) throw Finding("refused without a message");
  if (m.rfind(must_start_with, 0) != 0)
    throw Finding("refusal does not name its source '" + std::string(must_start_with) + "': " + m);
  return {false, m};
}

std::string saved(World& w, std::string_view owner) {
  std::ostringstream s;
  w.save(s, owner);
  return s.str();
}

// The promises an accepted state keeps (see entries.h).
void continue_restored(World& w, const std::string& owner) {
  const std::string once = saved(w, owner);
  World again;
  std::istringstream in(once);
  try {
    if (again.restore(in, "saved again") != owner) throw Finding("the owner's bytes changed on the way through save");
  } catch (const InputError& e) {
    throw Finding(std::string("a state this build saved is refused: ") + e.what());
  }
  if (saved(again, owner) != once) throw Finding("a restored state saves different bytes the second time");
  try {
    w.step();
  } catch (const InstabilityError& e) {
    refused(e);
  } catch (const InputError& e) {
    refused(e);
  }
}

std::uint64_t fnv1a(std::string_view bytes) {  // the checksum of core/world_io.cpp's header
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

void put_u64(std::string& s, std::size_t at, std::uint64_t v) {
  for (std::size_t i = 0; i < 8; ++i) s[at + i] = static_cast<char>((v >> (8 * i)) & 0xffu);
}

}  // namespace

Outcome check_case(std::string_view bytes) {
  const std::size_t nul = bytes.find('\0');
  const std::string_view text = bytes.substr(0, nul);
  try {
    auto reader = cases::CaseReader::from_string(text, "fuzz.toml");
    for (std::size_t at = nul; at != std::string_view::npos;) {
      const std::size_t next = bytes.find('\0', at + 1);
      reader.set(bytes.substr(at + 1, next == std::string_view::npos ? std::string_view::npos : next - at - 1));
      at = next;
    }
    cases::check_case(reader);
    return {true, {}};
  } catch (const cases::CaseError& e) {
    return refused(e);
  } catch (const InputError& e) {
    return refused(e);
  }
}

Outcome restore_state(std::string_view bytes) {
  World w;
  std::string owner;
  try {
    std::istringstream in{std::string(bytes)};
    owner = w.restore(in, kStateSource);
  } catch (const InputError& e) {
    return refused(e, std::string(kStateSource) + ": ");
  }
  continue_restored(w, owner);
  return {true, {}};
}

void restore_state_and_restamped(std::string_view bytes) {
  restore_state(bytes);
  constexpr std::size_t kHeader = 32;  // magic, version, flags, size, checksum (core/world_io.cpp)
  if (bytes.size() < kHeader) return;
  std::string stamped(bytes);
  const std::string_view payload = std::string_view(stamped).substr(kHeader);
  put_u64(stamped, 16, payload.size());
  put_u64(stamped, 24, fnv1a(payload));
  if (stamped != bytes) restore_state(stamped);
}

}  // namespace sb::fuzz
