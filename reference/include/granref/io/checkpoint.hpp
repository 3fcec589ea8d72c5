#pragma once
// Checkpoints: the whole state of a run in one self-describing binary file.
//
// Layout (little-endian):
//   magic      16 bytes  "GRANREF-CKPT\r\n\x1a\n"  (catches text-mode mangling)
//   version    u32       kCheckpointVersion; any other version is refused
//   hdr_bytes  u64       length of the header
//   header     JSON      granref version, parameters (as the case-file TOML),
//                        every scalar of the System (its scene kind and contact table too), the protocol's own state,
//                        and the list of arrays that follow (name, type, count)
//   arrays     raw       particle positions, velocities, forces, angular
//                        velocities, torques (f64), bodies (u8), the top plate's
//                        member offsets (f64), the contact histories: pair keys
//                        (u64) and xi (f64, 3 per pair)
//   total      u64       number of bytes before this field
//   crc32      u32       CRC-32 of every byte before this field
// Forces are part of the state: velocity Verlet carries f(t) into the next
// step, and they were computed with half-step velocities that are not stored.
// The reader checks size, magic, version, lengths and CRC before it parses
// anything, so a truncated, corrupted or foreign file is refused whole, never
// half-read. Writing goes through AtomicFile (.partial, fsync, rename).
#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "granref/core/errors.hpp"
#include "granref/core/params.hpp"
#include "granref/core/system.hpp"

namespace granref {

// Version 2 added rotation (w, torques) and the contact histories; version 1
// files (frictionless) still load, with those zero or empty. Version 3 adds
// a box periodic in z (the scalar Lz > 0); a state whose z is open is still
// written as version 2, so that every reader of version 2 reads it, and a
// reader that knows no periodic z refuses the rest. The header's scalars
// name the scene that built the state ("scene") and hold its contact table
// ("contact_table", every constant); a reader finds them absent in files
// written before and takes the stick-slip scene of the parameters then.
// Version 4 holds grains of their own sizes (arrays radius and mass, the
// contact table's sizes, reach and per-particle constants), with z open or
// periodic; a state of equal spheres is still written as version 2 or 3, so
// that older readers read every file they can hold.
constexpr std::uint32_t kCheckpointVersion = 4;

class CheckpointError : public InputError {
 public:
  using InputError::InputError;
};

// A checkpoint as read: io/ parses and checks the file, it builds nothing.
// What a file written before the contact model was recorded lacks (that
// model, contact_recorded = false) and the check that the arrays make a
// state of its scene are complete_checkpoint's (protocol/state.hpp), which
// every command that runs a state calls.
struct Checkpoint {
  Params params;
  System system;
  nlohmann::json protocol;  // what the writing protocol needs to resume (slip detector, outputs, ...)
  nlohmann::json header;    // the whole header, for inspection
  bool contact_recorded = true;  // the header holds the contact model ("contact_table")
};

// protocol: any JSON object; stored verbatim and returned by read_checkpoint.
void write_checkpoint(const std::string& path, const System& s, const Params& P,
                      const nlohmann::json& protocol = nlohmann::json::object());
std::string checkpoint_bytes(const System& s, const Params& P, const nlohmann::json& protocol);
Checkpoint read_checkpoint(const std::string& path);
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& source);

// Bitwise equality of two states (every particle array and scalar), for tests
// and for the resume check; returns an empty string or the first difference.
std::string first_difference(const System& a, const System& b);

}  // namespace granref
