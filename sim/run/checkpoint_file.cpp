#include "sim/run/checkpoint_file.hpp"

#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/core/output_file.hpp"
#include "sim/engine/checkpoint.hpp"

namespace pushbelt {
namespace {

constexpr char magic[9] = "PBCKPT\r\n";
constexpr std::size_t header_bytes = 8 + 4 * 8;
constexpr const char* what_resumes = "a checkpoint.bin written by `pushbelt run` of this build in the folder of its scenario.yaml";

void io(StateArchive& a, RunLoopState& s) {
  io_all(a, s.next_step, s.samples, s.last, s.frame, s.timeseries_bytes, s.wall_time, s.source);
}

// Every piece in one order, for both directions.
void io_parts(StateArchive& a, const CheckpointParts& p) {
  io(a, p.loop);
  io(a, p.data);
  io(a, p.steady);
  io(a, p.steady_dist);
  io(a, p.tail_dist);
  io(a, p.steady_follow);
  io(a, p.tail_follow);
  io(a, p.results);
}

std::uint64_t word_at(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  return v;
}

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

}  // namespace

void write_checkpoint(const std::string& path, const std::string& scenario_yaml, const CheckpointParts& parts) {
  StateArchive payload = StateArchive::writer();
  io_parts(payload, parts);
  StateArchive head = StateArchive::writer();
  for (std::uint64_t w : {checkpoint_version, fnv1a64(scenario_yaml), std::uint64_t(payload.bytes().size()), fnv1a64(payload.bytes())}) {
    head.word(w);
  }
  std::string file(magic, 8);
  file += head.bytes();
  file += payload.bytes();
  atomic_write_file(path, file);
}

void read_checkpoint(const std::string& path, const std::string& scenario_yaml, const CheckpointParts& parts) {
  auto refuse = [&](const std::string& problem) { throw InputError(path, 0, "", problem, what_resumes); };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) refuse("no checkpoint to resume from (" + std::string(std::strerror(errno)) + ")");
  if (!S_ISREG(st.st_mode)) refuse("not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse("cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  if (bytes.size() < header_bytes || std::memcmp(bytes.data(), magic, 8) != 0) refuse("not a pushbelt checkpoint (no checkpoint header)");
  const std::uint64_t version = word_at(bytes, 8), hash = word_at(bytes, 16), length = word_at(bytes, 24), sum = word_at(bytes, 32);
  if (version != checkpoint_version) {
    refuse("checkpoint format version " + std::to_string(version) + ", this build reads version " + std::to_string(checkpoint_version));
  }
  if (hash != fnv1a64(scenario_yaml)) {
    refuse("a checkpoint of another scenario (scenario hash " + hex(hash) + ", the folder's scenario.yaml has " +
           hex(fnv1a64(scenario_yaml)) + ")");
  }
  if (length != bytes.size() - header_bytes) {
    refuse("damaged: " + std::to_string(bytes.size() - header_bytes) + " payload bytes where the header says " + std::to_string(length));
  }
  const std::string_view payload(bytes.data() + header_bytes, bytes.size() - header_bytes);
  if (fnv1a64(payload) != sum) refuse("damaged: the checksum of its contents does not match (checksum " + hex(sum) + ")");
  try {
    StateArchive a = StateArchive::reader(payload);
    io_parts(a, parts);
    if (!a.at_end()) refuse("damaged: bytes are left over after the state");
  } catch (const ArchiveError& e) {
    refuse(std::string("damaged: ") + e.what());
  }
}

}  // namespace pushbelt
