// Cuts the byte stream of a link into lines (CR, LF or CR LF terminated) of bounded length, and
// reports what it had to drop. No I/O: the transport hands it bytes.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "link_auth.hpp"
#include "vehicle_protocol.hpp"

namespace auv::link {

struct LinkEvent {
  bool is_line = false;  // true: line holds a complete line without its terminator
  std::string line;
  ParseError error = ParseError::kTruncated;  // when !is_line: why bytes were dropped
};

class LineAssembler {
 public:
  explicit LineAssembler(std::size_t max_length) : max_length_(max_length) {}

  // Appends the events of these bytes to out. A '$' inside a line starts a new line (NMEA resync):
  // the fragment before it is dropped as truncated (or as bad framing when it had no '$' itself).
  // A line growing past max_length is dropped once as too long, up to its terminator or next '$'.
  void feed(std::string_view bytes, std::vector<LinkEvent>& out);
  // A datagram ended: a line it left open is truncated (lines never span datagrams).
  void end_of_packet(std::vector<LinkEvent>& out);

 private:
  void drop_fragment(std::vector<LinkEvent>& out);
  std::size_t max_length_;
  std::string buffer_;
  bool discarding_ = false;  // inside a line already dropped as too long
};

// What a receiver gets from the link: a valid sentence, or why a line was dropped.
struct Received {
  std::optional<Sentence> sentence;
  ParseError error = ParseError::kTruncated;  // when !sentence
  std::string detail;
  std::string line;     // with a sentence: the line it came from (without CR LF)
  bool tagged = false;  // with a sentence: the line carried a tag
};

// Line assembler + parser (+ tag check with a key): bytes of the link in, sentences and drop
// reasons out.
class SentenceReader {
 public:
  // key: the link's key, or null for no authentication. Copied: the reader keeps its own.
  explicit SentenceReader(std::size_t max_length, const LinkKey* key = nullptr);
  // Tags checked by verifier (not owned; it must outlive the reader): a link with a handshake,
  // whose tick sentences carry the session's key (link_handshake.hpp).
  SentenceReader(std::size_t max_length, TagVerifier& verifier);
  // packet_end: the bytes were one whole datagram.
  std::vector<Received> feed(std::string_view bytes, bool packet_end);
  bool authenticates() const { return auth_ != nullptr || verifier_ != nullptr; }

 private:
  LineAssembler assembler_;
  std::size_t max_length_;
  std::unique_ptr<Authenticator> auth_;
  TagVerifier* verifier_ = nullptr;
  std::vector<LinkEvent> events_;
};

}  // namespace auv::link
