#pragma once
// An MCAP file (https://mcap.dev/spec, major version 0) written from the published spec: the
// magic, a Header, the data section (Schema and Channel records as they are added, then the
// messages in zstd-compressed Chunks of about 1 MiB, each followed by its Message Index
// records), DataEnd with the data section's CRC-32, a summary section (the schemas, channels,
// Chunk Indexes and Statistics) with its Summary Offsets, and the Footer with the summary's
// CRC-32 — what an indexed reader (Foxglove) needs to seek. Messages are given in log-time order.
// Built in memory and written by the caller in one piece (a run's file is a few MB).

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hil::bench {

class McapWriter {
 public:
  explicit McapWriter(std::string_view library);  // "hilbench 0.1.0"
  // Ids from 1 (0 means "no schema" to readers). Schemas and channels before their messages.
  std::uint16_t addSchema(std::string_view name, std::string_view encoding, std::string_view data);
  std::uint16_t addChannel(std::uint16_t schema, std::string_view topic, std::string_view message_encoding);
  void message(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data);
  // The whole file. The writer is spent afterwards.
  std::string finish();

 private:
  struct Record {
    std::uint8_t opcode;
    std::string body;
  };
  void append(std::string& to, const Record& r) const;
  void flushChunk();
  std::string out_;
  std::vector<Record> schemas_, channels_, chunk_indexes_;  // for the summary section
  std::string chunk_;                                        // the open chunk's records, uncompressed
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // channel: (time, offset in chunk_)
  std::uint64_t chunk_first_ns_ = UINT64_MAX, chunk_last_ns_ = 0;
  std::map<std::uint16_t, std::uint64_t> counts_;  // messages per channel
  std::uint64_t messages_ = 0, first_ns_ = UINT64_MAX, last_ns_ = 0;
};

}  // namespace hil::bench
