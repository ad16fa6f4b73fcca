// The MCAP writer against the specification, read back by a small reader of this test's own: magic,
// record opcodes and lengths, chunks and their boundaries, message indexes, the summary and its
// offsets, the footer, and the CRCs.
#include "auv/common/mcap_writer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using auv::mcap::crc32;
using auv::mcap::Opcode;
using auv::mcap::Writer;

namespace {

// Little-endian fields of a byte string, read in order; a read past the end fails the test.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t at = 0, std::size_t end = std::string::npos)
      : s_(bytes), at_(at), end_(end == std::string::npos ? bytes.size() : end) {}
  std::uint64_t uint(int bytes) {
    need(static_cast<std::size_t>(bytes));
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s_[at_ + i])) << (8 * i);
    at_ += static_cast<std::size_t>(bytes);
    return v;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(uint(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(uint(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(uint(4)); }
  std::uint64_t u64() { return uint(8); }
  std::string take(std::size_t n) {
    need(n);
    std::string out = s_.substr(at_, n);
    at_ += n;
    return out;
  }
  std::string str() { return take(u32()); }
  std::map<std::string, std::string> string_map() {
    const std::uint32_t n = u32();
    Cursor m(s_, at_, at_ + n);
    at_ += n;
    std::map<std::string, std::string> out;
    while (!m.done()) {
      std::string k = m.str();
      out[k] = m.str();
    }
    return out;
  }
  std::map<std::uint16_t, std::uint64_t> id_map() {
    const std::uint32_t n = u32();
    Cursor m(s_, at_, at_ + n);
    at_ += n;
    std::map<std::uint16_t, std::uint64_t> out;
    while (!m.done()) {
      const std::uint16_t k = m.u16();
      out[k] = m.u64();
    }
    return out;
  }
  bool done() const { return at_ >= end_; }
  std::size_t at() const { return at_; }

 private:
  void need(std::size_t n) const {
    if (at_ + n > end_) throw std::out_of_range("read past the end at " + std::to_string(at_));
  }
  const std::string& s_;
  std::size_t at_, end_;
};

struct Record {
  Opcode op;
  std::size_t offset;  // of the opcode, from the start of the file (or of the chunk's records)
  std::size_t length;  // opcode + length prefix + content
  std::string content;
};

// The records of bytes[from, to): <opcode><uint64 length><content>...
std::vector<Record> records(const std::string& bytes, std::size_t from, std::size_t to) {
  std::vector<Record> out;
  Cursor c(bytes, from, to);
  while (!c.done()) {
    const std::size_t at = c.at();
    const auto op = static_cast<Opcode>(c.u8());
    const std::uint64_t n = c.u64();
    out.push_back({op, at, static_cast<std::size_t>(9 + n), c.take(static_cast<std::size_t>(n))});
  }
  return out;
}

// A whole file: the leading and trailing magic checked, the records in between.
std::vector<Record> walk(const std::string& file) {
  EXPECT_GE(file.size(), 16u);
  EXPECT_EQ(file.substr(0, 8), std::string(auv::mcap::kMagic, 8));
  EXPECT_EQ(file.substr(file.size() - 8), std::string(auv::mcap::kMagic, 8));
  return records(file, 8, file.size() - 8);
}

std::vector<Opcode> opcodes(const std::vector<Record>& rs) {
  std::vector<Opcode> out;
  for (const Record& r : rs) out.push_back(r.op);
  return out;
}

const Record& at_offset(const std::vector<Record>& rs, std::uint64_t offset) {
  for (const Record& r : rs)
    if (r.offset == offset) return r;
  throw std::out_of_range("no record at offset " + std::to_string(offset));
}

struct Chunk {
  std::uint64_t start, end, uncompressed_size;
  std::uint32_t crc;
  std::string compression, records;
};
Chunk parse_chunk(const Record& r) {
  Cursor c(r.content);
  Chunk k;
  k.start = c.u64();
  k.end = c.u64();
  k.uncompressed_size = c.u64();
  k.crc = c.u32();
  k.compression = c.str();
  k.records = c.take(static_cast<std::size_t>(c.u64()));
  EXPECT_TRUE(c.done());
  return k;
}

struct Message {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::string data;
};
Message parse_message(const Record& r) {
  Cursor c(r.content);
  Message m;
  m.channel = c.u16();
  m.sequence = c.u32();
  m.log_time = c.u64();
  m.publish_time = c.u64();
  m.data = r.content.substr(c.at());
  return m;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> parse_index(const Record& r, std::uint16_t* channel) {
  Cursor c(r.content);
  *channel = c.u16();
  const std::uint32_t n = c.u32();
  EXPECT_EQ(n % 16, 0u);
  std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
  for (std::uint32_t i = 0; i < n / 16; ++i) {
    const std::uint64_t t = c.u64();
    out.emplace_back(t, c.u64());
  }
  EXPECT_TRUE(c.done());
  return out;
}

struct ChunkIndex {
  std::uint64_t start, end, chunk_offset, chunk_length;
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  std::uint64_t index_length;
  std::string compression;
  std::uint64_t compressed_size, uncompressed_size;
};
ChunkIndex parse_chunk_index(const Record& r) {
  Cursor c(r.content);
  ChunkIndex i;
  i.start = c.u64();
  i.end = c.u64();
  i.chunk_offset = c.u64();
  i.chunk_length = c.u64();
  i.index_offsets = c.id_map();
  i.index_length = c.u64();
  i.compression = c.str();
  i.compressed_size = c.u64();
  i.uncompressed_size = c.u64();
  EXPECT_TRUE(c.done());
  return i;
}

std::vector<std::uint8_t> payload(const std::string& s) { return {s.begin(), s.end()}; }

void put(Writer& w, std::uint16_t channel, std::uint64_t t, const std::string& data, std::uint32_t seq = 0) {
  const auto p = payload(data);
  w.write_message(channel, seq, t, t - 5, p.data(), p.size());
}

// Three messages on two channels of one schema, one chunk.
std::string small_file() {
  std::ostringstream out;
  Writer w(out, {"", "mcap_writer_test", 1 << 20});
  const std::uint16_t s = w.add_schema("auv::msg::VehicleState", "omgidl", "module auv { };");
  const std::uint16_t a = w.add_channel(s, "auv/state", "cdr", {{"k", "v"}});
  const std::uint16_t b = w.add_channel(s, "auv/other", "cdr");
  put(w, a, 1000, "first", 7);
  put(w, b, 1500, "second");
  put(w, a, 2000, "third");
  w.finish();
  return out.str();
}

}  // namespace

TEST(Crc32, MatchesTheKnownCheckValue) {
  // The check value of CRC-32/ISO-HDLC (zlib, PNG, MCAP) over the nine ASCII digits.
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("", 0), 0u);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog", 43), 0x414FA339u);
}

TEST(Crc32, ContinuesAcrossPieces) { EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u); }

TEST(McapWriter, AnEmptyFileIsHeaderDataEndSummaryAndFooterBetweenMagics) {
  std::ostringstream out;
  Writer w(out, {"", "test", 1024});
  w.finish();
  const std::string file = out.str();
  const auto rs = walk(file);
  EXPECT_EQ(opcodes(rs), (std::vector<Opcode>{Opcode::kHeader, Opcode::kDataEnd, Opcode::kStatistics,
                                              Opcode::kSummaryOffset, Opcode::kFooter}));
  Cursor header(rs[0].content);
  EXPECT_EQ(header.str(), "");
  EXPECT_EQ(header.str(), "test");
  EXPECT_EQ(rs.back().length, 1u + 8u + 20u);  // the footer: two uint64 and a uint32
  EXPECT_EQ(w.bytes_written(), file.size());
}

TEST(McapWriter, RecordsComeInTheOrderOfTheSpecification) {
  const auto rs = walk(small_file());
  EXPECT_EQ(opcodes(rs), (std::vector<Opcode>{Opcode::kHeader, Opcode::kChunk, Opcode::kMessageIndex,
                                              Opcode::kMessageIndex, Opcode::kDataEnd, Opcode::kSchema,
                                              Opcode::kChannel, Opcode::kChannel, Opcode::kChunkIndex,
                                              Opcode::kStatistics, Opcode::kSummaryOffset, Opcode::kSummaryOffset,
                                              Opcode::kSummaryOffset, Opcode::kSummaryOffset, Opcode::kFooter}));
}

TEST(McapWriter, TheChunkHoldsSchemaChannelsAndMessagesWithItsCrc) {
  const auto rs = walk(small_file());
  const Chunk chunk = parse_chunk(rs[1]);
  EXPECT_EQ(chunk.compression, "");
  EXPECT_EQ(chunk.uncompressed_size, chunk.records.size());
  EXPECT_EQ(chunk.crc, crc32(chunk.records.data(), chunk.records.size()));
  EXPECT_EQ(chunk.start, 1000u);
  EXPECT_EQ(chunk.end, 2000u);
  const auto inner = records(chunk.records, 0, chunk.records.size());
  ASSERT_EQ(opcodes(inner), (std::vector<Opcode>{Opcode::kSchema, Opcode::kChannel, Opcode::kChannel, Opcode::kMessage,
                                                 Opcode::kMessage, Opcode::kMessage}));
  Cursor schema(inner[0].content);
  EXPECT_EQ(schema.u16(), 1u);
  EXPECT_EQ(schema.str(), "auv::msg::VehicleState");
  EXPECT_EQ(schema.str(), "omgidl");
  EXPECT_EQ(schema.str(), "module auv { };");
  EXPECT_TRUE(schema.done());
  Cursor channel(inner[1].content);
  EXPECT_EQ(channel.u16(), 0u);
  EXPECT_EQ(channel.u16(), 1u);
  EXPECT_EQ(channel.str(), "auv/state");
  EXPECT_EQ(channel.str(), "cdr");
  EXPECT_EQ(channel.string_map(), (std::map<std::string, std::string>{{"k", "v"}}));
  EXPECT_TRUE(channel.done());
  const Message first = parse_message(inner[3]);
  EXPECT_EQ(first.channel, 0u);
  EXPECT_EQ(first.sequence, 7u);
  EXPECT_EQ(first.log_time, 1000u);
  EXPECT_EQ(first.publish_time, 995u);
  EXPECT_EQ(first.data, "first");
  EXPECT_EQ(parse_message(inner[4]).data, "second");
}

TEST(McapWriter, MessageIndexesPointAtTheirMessagesInTheChunk) {
  const auto rs = walk(small_file());
  const Chunk chunk = parse_chunk(rs[1]);
  std::map<std::uint16_t, std::vector<std::string>> found;
  for (const Record* r : {&rs[2], &rs[3]}) {
    std::uint16_t channel = 0;
    for (const auto& [time, offset] : parse_index(*r, &channel)) {
      const auto inner = records(chunk.records, static_cast<std::size_t>(offset), chunk.records.size());
      ASSERT_EQ(inner.front().op, Opcode::kMessage);
      const Message m = parse_message(inner.front());
      EXPECT_EQ(m.channel, channel);
      EXPECT_EQ(m.log_time, time);
      found[channel].push_back(m.data);
    }
  }
  EXPECT_EQ(found, (std::map<std::uint16_t, std::vector<std::string>>{{0, {"first", "third"}}, {1, {"second"}}}));
}

TEST(McapWriter, TheFooterAndSummaryOffsetsPointAtTheirRecords) {
  const std::string file = small_file();
  const auto rs = walk(file);
  Cursor footer(rs.back().content);
  const std::uint64_t summary_start = footer.u64(), summary_offset_start = footer.u64();
  EXPECT_EQ(at_offset(rs, summary_start).op, Opcode::kSchema);
  EXPECT_EQ(at_offset(rs, summary_offset_start).op, Opcode::kSummaryOffset);
  std::map<Opcode, int> groups;
  for (const Record& r : rs) {
    if (r.op != Opcode::kSummaryOffset) continue;
    Cursor c(r.content);
    const auto op = static_cast<Opcode>(c.u8());
    const std::uint64_t start = c.u64(), length = c.u64();
    // Every record of [start, start + length) has the group's opcode, and the group is all of them.
    int n = 0;
    for (const Record& g : records(file, static_cast<std::size_t>(start), static_cast<std::size_t>(start + length))) {
      EXPECT_EQ(g.op, op);
      ++n;
    }
    int all = 0;
    for (const Record& g : rs) all += (g.op == op && g.offset >= summary_start && g.offset < summary_offset_start);
    EXPECT_EQ(n, all);
    groups[op] = n;
  }
  EXPECT_EQ(groups,
            (std::map<Opcode, int>{
                {Opcode::kSchema, 1}, {Opcode::kChannel, 2}, {Opcode::kChunkIndex, 1}, {Opcode::kStatistics, 1}}));
}

TEST(McapWriter, TheChunkIndexPointsAtTheChunkAndItsMessageIndexes) {
  const auto rs = walk(small_file());
  const Record* index_record = nullptr;
  for (const Record& r : rs)
    if (r.op == Opcode::kChunkIndex) index_record = &r;
  ASSERT_NE(index_record, nullptr);
  const ChunkIndex i = parse_chunk_index(*index_record);
  const Record& chunk = at_offset(rs, i.chunk_offset);
  EXPECT_EQ(chunk.op, Opcode::kChunk);
  EXPECT_EQ(chunk.length, i.chunk_length);
  EXPECT_EQ(i.start, 1000u);
  EXPECT_EQ(i.end, 2000u);
  EXPECT_EQ(i.compression, "");
  EXPECT_EQ(i.uncompressed_size, parse_chunk(chunk).records.size());
  EXPECT_EQ(i.compressed_size, i.uncompressed_size);
  ASSERT_EQ(i.index_offsets.size(), 2u);
  std::uint64_t total = 0;
  for (const auto& [channel, offset] : i.index_offsets) {
    const Record& r = at_offset(rs, offset);
    ASSERT_EQ(r.op, Opcode::kMessageIndex);
    std::uint16_t of = 99;
    parse_index(r, &of);
    EXPECT_EQ(of, channel);
    total += r.length;
  }
  EXPECT_EQ(i.index_length, total);
  EXPECT_EQ(i.chunk_offset + i.chunk_length, i.index_offsets.begin()->second);  // right after the chunk
}

TEST(McapWriter, StatisticsCountWhatIsInTheFile) {
  const auto rs = walk(small_file());
  const Record* stats = nullptr;
  for (const Record& r : rs)
    if (r.op == Opcode::kStatistics) stats = &r;
  ASSERT_NE(stats, nullptr);
  Cursor c(stats->content);
  EXPECT_EQ(c.u64(), 3u);  // messages
  EXPECT_EQ(c.u16(), 1u);  // schemas
  EXPECT_EQ(c.u32(), 2u);  // channels
  EXPECT_EQ(c.u32(), 0u);  // attachments
  EXPECT_EQ(c.u32(), 0u);  // metadata
  EXPECT_EQ(c.u32(), 1u);  // chunks
  EXPECT_EQ(c.u64(), 1000u);
  EXPECT_EQ(c.u64(), 2000u);
  EXPECT_EQ(c.id_map(), (std::map<std::uint16_t, std::uint64_t>{{0, 2}, {1, 1}}));
  EXPECT_TRUE(c.done());
}

TEST(McapWriter, DataEndAndFooterCarryTheCrcsOfTheirSections) {
  const std::string file = small_file();
  const auto rs = walk(file);
  const Record* data_end = nullptr;
  for (const Record& r : rs)
    if (r.op == Opcode::kDataEnd) data_end = &r;
  ASSERT_NE(data_end, nullptr);
  EXPECT_EQ(Cursor(data_end->content).u32(), crc32(file.data(), data_end->offset));
  const Record& footer = rs.back();
  Cursor f(footer.content);
  const std::uint64_t summary_start = f.u64();
  f.u64();
  const std::uint32_t summary_crc = f.u32();
  const std::size_t end = footer.offset + 1 + 8 + 8 + 8;  // up to and including summary_offset_start
  EXPECT_EQ(summary_crc, crc32(file.data() + summary_start, end - static_cast<std::size_t>(summary_start)));
  EXPECT_NE(summary_crc, 0u);
}

TEST(McapWriter, ChunksCloseAtTheirSizeAndOnFlush) {
  std::ostringstream out;
  Writer w(out, {"", "test", 300});
  const std::uint16_t c = w.add_channel(0, "t", "cdr");
  const std::string data(40, 'x');  // a message record: 9 + 22 + 40 = 71 bytes; the channel: 29
  for (std::uint64_t t = 1; t <= 10; ++t) put(w, c, 100 * t, data);
  w.flush_chunk();
  w.flush_chunk();  // nothing new: no empty chunk
  put(w, c, 2000, data);
  w.finish();
  const auto rs = walk(out.str());
  std::vector<std::pair<std::uint64_t, std::uint64_t>> spans;
  std::vector<std::size_t> sizes;
  std::size_t messages = 0;
  for (const Record& r : rs) {
    if (r.op != Opcode::kChunk) continue;
    const Chunk k = parse_chunk(r);
    spans.emplace_back(k.start, k.end);
    sizes.push_back(k.records.size());
    for (const Record& m : records(k.records, 0, k.records.size())) messages += m.op == Opcode::kMessage;
  }
  // 300 bytes are passed by the 4th message (29 + 4 x 71), then by the 5th of the next chunk; the
  // 10th message is flushed alone, and the last one is closed by finish().
  EXPECT_EQ(spans,
            (std::vector<std::pair<std::uint64_t, std::uint64_t>>{{100, 400}, {500, 900}, {1000, 1000}, {2000, 2000}}));
  EXPECT_EQ(sizes, (std::vector<std::size_t>{29 + 4 * 71, 5 * 71, 71, 71}));
  EXPECT_EQ(messages, 11u);
  int chunk_indexes = 0;
  for (const Record& r : rs) chunk_indexes += r.op == Opcode::kChunkIndex;
  EXPECT_EQ(chunk_indexes, 4);
}

TEST(McapWriter, MessageIndexesAreSortedByLogTime) {
  std::ostringstream out;
  Writer w(out, {"", "test", 1 << 20});
  const std::uint16_t c = w.add_channel(0, "t", "cdr");
  put(w, c, 300, "c");
  put(w, c, 100, "a");
  put(w, c, 200, "b");
  w.finish();
  const auto rs = walk(out.str());
  std::uint16_t channel = 0;
  std::vector<std::uint64_t> times;
  for (const Record& r : rs)
    if (r.op == Opcode::kMessageIndex)
      for (const auto& [t, offset] : parse_index(r, &channel)) times.push_back(t);
  EXPECT_EQ(times, (std::vector<std::uint64_t>{100, 200, 300}));
  EXPECT_EQ(parse_chunk(rs[1]).start, 100u);
  EXPECT_EQ(parse_chunk(rs[1]).end, 300u);
}

TEST(McapWriter, RefusesUnknownChannelsAndWritesAfterTheEnd) {
  std::ostringstream out;
  Writer w(out, {"", "test", 1024});
  const std::uint8_t byte = 0;
  EXPECT_THROW(w.write_message(0, 0, 0, 0, &byte, 1), std::invalid_argument);
  EXPECT_THROW(w.add_channel(3, "t", "cdr"), std::invalid_argument);
  w.finish();
  EXPECT_TRUE(w.finished());
  EXPECT_THROW(w.add_schema("a", "omgidl", ""), std::logic_error);
  EXPECT_THROW(w.finish(), std::logic_error);
}
