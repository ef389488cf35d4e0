#include "bench/mcap_writer.hpp"

#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <stdexcept>

namespace hil::bench {
namespace {

constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};
enum Opcode : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};
constexpr std::size_t kChunkBytes = 1u << 20;  // uncompressed records per chunk
constexpr int kZstdLevel = 1;                  // zstd's fastest: the JSON still shrinks about sevenfold

// Little-endian fields, as every MCAP integer is.
template <class T>
void put(std::string& s, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) s.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
}
void putString(std::string& s, std::string_view v) {  // uint32 length, then the bytes
  put<std::uint32_t>(s, static_cast<std::uint32_t>(v.size()));
  s.append(v);
}

std::uint32_t crc32Of(std::string_view bytes) {
  return static_cast<std::uint32_t>(::crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

}  // namespace

McapWriter::McapWriter(std::string_view library) {
  out_.append(kMagic);
  std::string header;
  putString(header, "");  // profile: none of the registered ones (ros1, ros2) applies
  putString(header, library);
  append(out_, {kHeader, header});
}

void McapWriter::append(std::string& to, const Record& r) const {
  to.push_back(static_cast<char>(r.opcode));
  put<std::uint64_t>(to, r.body.size());
  to.append(r.body);
}

std::uint16_t McapWriter::addSchema(std::string_view name, std::string_view encoding, std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  std::string b;
  put<std::uint16_t>(b, id);
  putString(b, name);
  putString(b, encoding);
  putString(b, data);  // bytes: uint32 length prefix, as a string's
  schemas_.push_back({kSchema, b});
  append(out_, schemas_.back());
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema, std::string_view topic, std::string_view message_encoding) {
  if (schema == 0 || schema > schemas_.size()) throw std::invalid_argument("McapWriter: no schema " + std::to_string(schema));
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  std::string b;
  put<std::uint16_t>(b, id);
  put<std::uint16_t>(b, schema);
  putString(b, topic);
  putString(b, message_encoding);
  put<std::uint32_t>(b, 0);  // metadata: an empty map (its byte length)
  channels_.push_back({kChannel, b});
  append(out_, channels_.back());
  counts_[id] = 0;
  return id;
}

void McapWriter::message(std::uint16_t channel, std::uint64_t log_time_ns, std::string_view data) {
  const auto count = counts_.find(channel);
  if (count == counts_.end()) throw std::invalid_argument("McapWriter: no channel " + std::to_string(channel));
  chunk_index_[channel].push_back({log_time_ns, chunk_.size()});
  chunk_.push_back(static_cast<char>(kMessage));
  put<std::uint64_t>(chunk_, 2 + 4 + 8 + 8 + data.size());
  put<std::uint16_t>(chunk_, channel);
  put<std::uint32_t>(chunk_, static_cast<std::uint32_t>(count->second));  // sequence: per channel
  put<std::uint64_t>(chunk_, log_time_ns);
  put<std::uint64_t>(chunk_, log_time_ns);  // publish time: the bench logs what it publishes when it does
  chunk_.append(data);
  ++count->second;
  ++messages_;
  first_ns_ = std::min(first_ns_, log_time_ns);
  last_ns_ = std::max(last_ns_, log_time_ns);
  chunk_first_ns_ = std::min(chunk_first_ns_, log_time_ns);
  chunk_last_ns_ = std::max(chunk_last_ns_, log_time_ns);
  if (chunk_.size() >= kChunkBytes) flushChunk();
}

// The open chunk as a Chunk record, its Message Index records after it, and its Chunk Index.
void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
  const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), kZstdLevel);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  compressed.resize(n);
  const std::uint64_t chunk_start = out_.size();
  std::string b;
  put<std::uint64_t>(b, chunk_first_ns_);
  put<std::uint64_t>(b, chunk_last_ns_);
  put<std::uint64_t>(b, chunk_.size());
  put<std::uint32_t>(b, crc32Of(chunk_));
  putString(b, "zstd");
  put<std::uint64_t>(b, compressed.size());
  b += compressed;
  append(out_, {kChunk, std::move(b)});
  const std::uint64_t chunk_length = out_.size() - chunk_start;
  std::string offsets;  // the Chunk Index's map: channel → its Message Index record
  put<std::uint32_t>(offsets, static_cast<std::uint32_t>(chunk_index_.size() * (2 + 8)));
  const std::uint64_t index_start = out_.size();
  for (const auto& [channel, entries] : chunk_index_) {
    put<std::uint16_t>(offsets, channel);
    put<std::uint64_t>(offsets, out_.size());
    std::string m;
    put<std::uint16_t>(m, channel);
    put<std::uint32_t>(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, at] : entries) {
      put<std::uint64_t>(m, t);
      put<std::uint64_t>(m, at);
    }
    append(out_, {kMessageIndex, std::move(m)});
  }
  std::string ci;
  put<std::uint64_t>(ci, chunk_first_ns_);
  put<std::uint64_t>(ci, chunk_last_ns_);
  put<std::uint64_t>(ci, chunk_start);
  put<std::uint64_t>(ci, chunk_length);
  ci += offsets;
  put<std::uint64_t>(ci, out_.size() - index_start);
  putString(ci, "zstd");
  put<std::uint64_t>(ci, n);
  put<std::uint64_t>(ci, chunk_.size());
  chunk_indexes_.push_back({kChunkIndex, std::move(ci)});
  chunk_.clear();
  chunk_index_.clear();
  chunk_first_ns_ = UINT64_MAX;
  chunk_last_ns_ = 0;
}

std::string McapWriter::finish() {
  flushChunk();
  std::string data_end;
  put<std::uint32_t>(data_end, crc32Of(out_));  // every byte before DataEnd, the magic included
  append(out_, {kDataEnd, data_end});

  const std::uint64_t summary_start = out_.size();
  std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;  // opcode, start, length
  const auto group = [&](std::uint8_t opcode, const std::vector<Record>& records) {
    const std::uint64_t start = out_.size();
    for (const Record& r : records) append(out_, r);
    groups.push_back({opcode, {start, out_.size() - start}});
  };
  group(kSchema, schemas_);
  group(kChannel, channels_);
  group(kChunkIndex, chunk_indexes_);
  std::string stats;
  put<std::uint64_t>(stats, messages_);
  put<std::uint16_t>(stats, static_cast<std::uint16_t>(schemas_.size()));
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(channels_.size()));
  put<std::uint32_t>(stats, 0);  // attachments
  put<std::uint32_t>(stats, 0);  // metadata
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(chunk_indexes_.size()));
  put<std::uint64_t>(stats, messages_ ? first_ns_ : 0);
  put<std::uint64_t>(stats, messages_ ? last_ns_ : 0);
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(counts_.size() * (2 + 8)));  // the map's byte length
  for (const auto& [channel, n] : counts_) {
    put<std::uint16_t>(stats, channel);
    put<std::uint64_t>(stats, n);
  }
  group(kStatistics, {{kStatistics, stats}});

  const std::uint64_t offsets_start = out_.size();
  for (const auto& [opcode, where] : groups) {
    std::string b;
    put<std::uint8_t>(b, opcode);
    put<std::uint64_t>(b, where.first);
    put<std::uint64_t>(b, where.second);
    append(out_, {kSummaryOffset, b});
  }
  // Footer: its CRC covers the summary sections and the footer's fields before the CRC.
  out_.push_back(static_cast<char>(kFooter));
  put<std::uint64_t>(out_, 8 + 8 + 4);
  put<std::uint64_t>(out_, summary_start);
  put<std::uint64_t>(out_, offsets_start);
  put<std::uint32_t>(out_, crc32Of(std::string_view(out_).substr(summary_start)));
  out_.append(kMagic);
  return std::move(out_);
}

}  // namespace hil::bench
