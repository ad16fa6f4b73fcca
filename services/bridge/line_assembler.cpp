#include "line_assembler.hpp"

namespace auv::link {

void LineAssembler::drop_fragment(std::vector<LinkEvent>& out) {
  if (!buffer_.empty()) {
    LinkEvent e;
    e.error = buffer_[0] == '$' ? ParseError::kTruncated : ParseError::kBadFraming;
    out.push_back(std::move(e));
  }
  buffer_.clear();
}

void LineAssembler::feed(std::string_view bytes, std::vector<LinkEvent>& out) {
  for (char c : bytes) {
    if (c == '\r' || c == '\n') {
      if (discarding_) {
        discarding_ = false;
      } else if (!buffer_.empty()) {
        LinkEvent e;
        e.is_line = true;
        e.line.swap(buffer_);
        out.push_back(std::move(e));
        buffer_.clear();
      }
      continue;
    }
    if (c == '$') {
      drop_fragment(out);
      discarding_ = false;
    } else if (discarding_) {
      continue;
    }
    buffer_.push_back(c);
    if (buffer_.size() > max_length_) {
      LinkEvent e;
      e.error = ParseError::kTooLong;
      out.push_back(std::move(e));
      buffer_.clear();
      discarding_ = true;
    }
  }
}

void LineAssembler::end_of_packet(std::vector<LinkEvent>& out) {
  discarding_ = false;
  drop_fragment(out);
}

SentenceReader::SentenceReader(std::size_t max_length, const LinkKey* key)
    : assembler_(max_length), max_length_(max_length), auth_(key ? std::make_unique<Authenticator>(*key) : nullptr) {}

SentenceReader::SentenceReader(std::size_t max_length, TagVerifier& verifier)
    : assembler_(max_length), max_length_(max_length), verifier_(&verifier) {}

std::vector<Received> SentenceReader::feed(std::string_view bytes, bool packet_end) {
  events_.clear();
  assembler_.feed(bytes, events_);
  if (packet_end) assembler_.end_of_packet(events_);
  std::vector<Received> out;
  out.reserve(events_.size());
  for (auto& e : events_) {
    Received r;
    if (e.is_line) {
      ParseResult p = verifier_ ? parse_sentence(e.line, max_length_, *verifier_)
                                : parse_sentence(e.line, max_length_, auth_.get());
      r.sentence = std::move(p.sentence);
      r.error = p.error;
      r.detail = std::move(p.detail);
      r.tagged = p.tagged;
      if (r.sentence) r.line = std::move(e.line);
    } else {
      r.error = e.error;
      r.detail = e.error == ParseError::kTooLong     ? "a line longer than " + std::to_string(max_length_) + " bytes"
                 : e.error == ParseError::kTruncated ? "a line cut short before its CR LF"
                                                     : "bytes outside any sentence";
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace auv::link
