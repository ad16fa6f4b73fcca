#include "auv/common/mcap_writer.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

namespace auv::mcap {

const char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

namespace {

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

// The little-endian serialization of the specification's field types, appended to a string.
class Fields {
 public:
  Fields& u8(std::uint8_t v) {
    s_.push_back(static_cast<char>(v));
    return *this;
  }
  Fields& u16(std::uint16_t v) { return little_endian(v, 2); }
  Fields& u32(std::uint32_t v) { return little_endian(v, 4); }
  Fields& u64(std::uint64_t v) { return little_endian(v, 8); }
  Fields& str(const std::string& v) {  // String: uint32 byte length, then the bytes
    u32(length32(v.size()));
    s_ += v;
    return *this;
  }
  Fields& raw(const std::string& v) {
    s_ += v;
    return *this;
  }
  Fields& string_map(const std::map<std::string, std::string>& m) {  // Map<string, string>
    Fields entries;
    for (const auto& [k, v] : m) entries.str(k).str(v);
    return str(entries.s_);
  }
  Fields& id_map(const std::map<std::uint16_t, std::uint64_t>& m) {  // Map<uint16, uint64>
    Fields entries;
    for (const auto& [k, v] : m) entries.u16(k).u64(v);
    return str(entries.s_);
  }
  const std::string& bytes() const { return s_; }

  static std::uint32_t length32(std::size_t n) {
    if (n > 0xFFFFFFFFu) throw std::length_error("mcap: a field longer than 4 GiB");
    return static_cast<std::uint32_t>(n);
  }

 private:
  Fields& little_endian(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) s_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
    return *this;
  }
  std::string s_;
};

// <opcode><uint64 content length><content>
std::string record(Opcode op, const Fields& content) {
  Fields r;
  r.u8(static_cast<std::uint8_t>(op)).u64(content.bytes().size()).raw(content.bytes());
  return r.bytes();
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = crc_table();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

Writer::Writer(std::ostream& out, WriterOptions options) : out_(out), options_(std::move(options)) {
  emit(std::string(kMagic, sizeof kMagic), true);
  Fields header;
  header.str(options_.profile).str(options_.library);
  emit(record(Opcode::kHeader, header), true);
}

void Writer::check_open() const {
  if (finished_) throw std::logic_error("mcap: the file is finished");
}

std::string Writer::schema_record(std::uint16_t id) const {
  const SchemaInfo& s = schemas_.at(id - 1u);
  Fields f;
  f.u16(id).str(s.name).str(s.encoding).str(s.data);  // data: uint32 length-prefixed bytes
  return record(Opcode::kSchema, f);
}

std::string Writer::channel_record(std::uint16_t id) const {
  const ChannelInfo& c = channels_.at(id);
  Fields f;
  f.u16(id).u16(c.schema_id).str(c.topic).str(c.message_encoding).string_map(c.metadata);
  return record(Opcode::kChannel, f);
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  check_open();
  if (schemas_.size() >= 0xFFFFu) throw std::length_error("mcap: too many schemas");
  schemas_.push_back({name, encoding, data});
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  chunk_records_ += schema_record(id);
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  check_open();
  if (schema_id > schemas_.size()) throw std::invalid_argument("mcap: channel " + topic + " of an unknown schema");
  if (channels_.size() > 0xFFFFu) throw std::length_error("mcap: too many channels");
  channels_.push_back({schema_id, topic, message_encoding, metadata});
  const auto id = static_cast<std::uint16_t>(channels_.size() - 1);
  chunk_records_ += channel_record(id);
  return id;
}

void Writer::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                           std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  check_open();
  if (channel_id >= channels_.size()) throw std::invalid_argument("mcap: a message on an unknown channel");
  Fields f;
  f.u16(channel_id).u32(sequence).u64(log_time).u64(publish_time);
  f.raw(std::string(reinterpret_cast<const char*>(data), size));  // Bytes: the rest of the record
  chunk_index_[channel_id].emplace_back(log_time, chunk_records_.size());
  chunk_records_ += record(Opcode::kMessage, f);
  chunk_start_time_ = chunk_has_messages_ ? std::min(chunk_start_time_, log_time) : log_time;
  chunk_end_time_ = chunk_has_messages_ ? std::max(chunk_end_time_, log_time) : log_time;
  start_time_ = message_count_ > 0 ? std::min(start_time_, log_time) : log_time;
  end_time_ = message_count_ > 0 ? std::max(end_time_, log_time) : log_time;
  chunk_has_messages_ = true;
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_records_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  check_open();
  if (chunk_records_.empty()) return;
  const std::uint64_t start = chunk_has_messages_ ? chunk_start_time_ : 0;
  const std::uint64_t end = chunk_has_messages_ ? chunk_end_time_ : 0;
  Fields chunk;
  chunk.u64(start).u64(end).u64(chunk_records_.size());
  chunk.u32(crc32(chunk_records_.data(), chunk_records_.size()));
  chunk.str("");  // compression: none
  chunk.u64(chunk_records_.size()).raw(chunk_records_);
  const std::string chunk_record = record(Opcode::kChunk, chunk);

  // One MessageIndex per channel of the chunk, in channel order, each sorted by log time.
  const std::uint64_t chunk_offset = offset_;
  std::uint64_t index_offset = chunk_offset + chunk_record.size();
  std::string indexes;
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  for (auto& [channel, entries] : chunk_index_) {
    std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Fields pairs;
    for (const auto& [time, offset] : entries) pairs.u64(time).u64(offset);
    Fields index;
    index.u16(channel).str(pairs.bytes());  // Array<Tuple<Timestamp, uint64>>: uint32 byte length
    const std::string r = record(Opcode::kMessageIndex, index);
    index_offsets[channel] = index_offset;
    index_offset += r.size();
    indexes += r;
  }

  Fields chunk_index;
  chunk_index.u64(start).u64(end).u64(chunk_offset).u64(chunk_record.size()).id_map(index_offsets);
  chunk_index.u64(indexes.size()).str("").u64(chunk_records_.size()).u64(chunk_records_.size());
  chunk_index_records_.push_back(record(Opcode::kChunkIndex, chunk_index));
  ++chunk_count_;

  chunk_records_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  emit(chunk_record + indexes, true);
}

void Writer::finish() {
  check_open();
  flush_chunk();
  Fields data_end;
  data_end.u32(data_crc_);
  emit(record(Opcode::kDataEnd, data_end), false);

  // The summary, grouped by opcode; a SummaryOffset record per group.
  const std::uint64_t summary_start = offset_;
  std::string summary, offsets;
  auto group = [&](Opcode op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t group_start = summary_start + summary.size();
    for (const std::string& r : records) summary += r;
    Fields f;
    f.u8(static_cast<std::uint8_t>(op)).u64(group_start).u64(summary_start + summary.size() - group_start);
    offsets += record(Opcode::kSummaryOffset, f);
  };
  std::vector<std::string> schema_records, channel_records;
  for (std::size_t i = 0; i < schemas_.size(); ++i) schema_records.push_back(schema_record(i + 1));
  for (std::size_t i = 0; i < channels_.size(); ++i) channel_records.push_back(channel_record(i));
  Fields stats;
  stats.u64(message_count_).u16(static_cast<std::uint16_t>(schemas_.size()));
  stats.u32(static_cast<std::uint32_t>(channels_.size())).u32(0).u32(0).u32(chunk_count_);
  stats.u64(start_time_).u64(end_time_).id_map(channel_message_counts_);
  group(Opcode::kSchema, schema_records);
  group(Opcode::kChannel, channel_records);
  group(Opcode::kChunkIndex, chunk_index_records_);
  group(Opcode::kStatistics, {record(Opcode::kStatistics, stats)});

  const std::uint64_t summary_offset_start = summary_start + summary.size();
  // The footer's CRC covers the summary, the summary offsets and the footer up to this field.
  Fields footer_head;
  footer_head.u8(static_cast<std::uint8_t>(Opcode::kFooter)).u64(8 + 8 + 4);
  footer_head.u64(summary_start).u64(summary_offset_start);
  std::uint32_t crc = crc32(summary.data(), summary.size());
  crc = crc32(offsets.data(), offsets.size(), crc);
  crc = crc32(footer_head.bytes().data(), footer_head.bytes().size(), crc);
  Fields footer_crc;
  footer_crc.u32(crc);
  emit(summary + offsets + footer_head.bytes() + footer_crc.bytes() + std::string(kMagic, sizeof kMagic), false);
  out_.flush();
  finished_ = true;
}

void Writer::emit(const std::string& bytes, bool in_data_section) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw std::runtime_error("mcap: writing to the stream failed");
  offset_ += bytes.size();
  if (in_data_section) data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
}

}  // namespace auv::mcap
