#include "fault_injection.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace auv::emulator {
namespace {

std::uint64_t to_count(const std::string& text, const std::string& item) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("'" + item + "': '" + text + "' is not a tick number");
  return std::stoull(text);
}

double to_positive(const std::string& text, const std::string& item) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(v > 0) || v > 1e7)
    throw std::invalid_argument("'" + item + "': '" + text + "' is not a positive number");
  return v;
}

std::string framed(const std::string& body) {
  char sum[8];
  std::snprintf(sum, sizeof sum, "*%02X", link::nmea_checksum(body));
  return "$" + body + sum;
}

}  // namespace

const char* to_string(AttackKind k) {
  switch (k) {
    case AttackKind::kFuture:
      return "future";
    case AttackKind::kPast:
      return "past";
    case AttackKind::kForged:
      return "forged";
    case AttackKind::kBadTag:
      return "badtag";
    case AttackKind::kReplay:
      return "replay";
    case AttackKind::kGlitch:
      return "glitch";
    case AttackKind::kHijack:
      return "hijack";
  }
  return "unknown";
}

std::vector<Attack> parse_attacks(const std::string& spec) {
  std::vector<Attack> out;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = spec.find(',', start);
    const std::string item = spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t at = item.find('@');
    if (at == std::string::npos) throw std::invalid_argument("'" + item + "': expected KIND@TICK");
    const std::string name = item.substr(0, at);
    Attack a{AttackKind::kFuture, to_count(item.substr(at + 1), item)};
    bool known = false;
    for (AttackKind k : {AttackKind::kFuture, AttackKind::kPast, AttackKind::kForged, AttackKind::kBadTag,
                         AttackKind::kReplay, AttackKind::kGlitch, AttackKind::kHijack})
      if (name == to_string(k)) a.kind = k, known = true;
    if (!known)
      throw std::invalid_argument("'" + item + "': no attack '" + name +
                                  "' (future, past, forged, badtag, replay, glitch, hijack)");
    out.push_back(a);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double hijacked_demand(const std::vector<Attack>& attacks, std::uint64_t k, double delta_rad) {
  for (const Attack& a : attacks)
    if (a.tick == k && a.kind == AttackKind::kHijack)
      return (delta_rad >= 0 ? -1.0 : 1.0) * kHijackDemandDeg * 3.14159265358979323846 / 180.0;
  return delta_rad;
}

FloodSpec parse_flood(const std::string& spec) {
  const std::size_t colon = spec.find(':'), at = spec.find('@');
  if (colon == std::string::npos || at == std::string::npos || at < colon)
    throw std::invalid_argument("'" + spec + "': expected RATE:SECONDS@TICK");
  FloodSpec f;
  f.rate_per_s = to_positive(spec.substr(0, colon), spec);
  f.seconds = to_positive(spec.substr(colon + 1, at - colon - 1), spec);
  f.tick = to_count(spec.substr(at + 1), spec);
  return f;
}

std::string attack_lines(AttackKind kind, const link::NavSentence& nav_k, const std::string& sent_k,
                         const std::string& sent_k_minus_5, link::Authenticator* auth, link::Authenticator& other_key) {
  link::NavSentence n = nav_k;
  switch (kind) {
    case AttackKind::kFuture:
      n.seq = nav_k.seq + 1000000;
      return link::encode(n, auth);
    case AttackKind::kPast:
      n.seq = nav_k.seq >= 10 ? nav_k.seq - 10 : 0;
      return link::encode(n, auth);
    case AttackKind::kForged:
    case AttackKind::kBadTag:
      n.seq = nav_k.seq + 1;
      n.stamp_s = nav_k.stamp_s;
      n.x_m = nav_k.x_m + kForgedOffset_m;
      return link::encode(n, kind == AttackKind::kBadTag ? &other_key : nullptr);
    case AttackKind::kReplay:
      return sent_k_minus_5 + sent_k;
    case AttackKind::kGlitch:
      return "";  // the emulator shifts its own navigation instead
    case AttackKind::kHijack:
      return "";  // the emulator flies the forged demand instead (hijacked_demand)
  }
  return "";
}

std::string recording_entry(const std::string& phase, bool sent, std::string_view line) {
  return phase + (sent ? " tx " : " rx ") + std::string(line) + "\n";
}

std::size_t RecordedLines::size() const {
  std::size_t n = 0;
  for (const auto& [phase, lines] : sent) n += lines.size();
  for (const auto& [phase, lines] : received) n += lines.size();
  return n;
}

RecordedLines parse_recording(const std::string& text) {
  RecordedLines r;
  std::istringstream in(text);
  std::string entry;
  for (std::size_t number = 1; std::getline(in, entry); ++number) {
    if (entry.empty()) continue;
    const std::size_t a = entry.find(' '), b = a == std::string::npos ? a : entry.find(' ', a + 1);
    const std::string phase = entry.substr(0, a);
    const std::string direction = b == std::string::npos ? "" : entry.substr(a + 1, b - a - 1);
    const bool phase_ok =
        phase == kHelloPhase || (!phase.empty() && phase.find_first_not_of("0123456789") == std::string::npos);
    if (!phase_ok || (direction != "tx" && direction != "rx") || b + 1 >= entry.size())
      throw std::invalid_argument("entry " + std::to_string(number) +
                                  ": expected '<hello|tick> <tx|rx> <line>', got '" + entry.substr(0, 40) + "'");
    (direction == "tx" ? r.sent : r.received)[phase].push_back(entry.substr(b + 1));
  }
  return r;
}

std::string junk_datagram(std::uint64_t i) {
  const std::string n = std::to_string(i);
  switch (i % 8) {
    case 0:
      return "garbage " + n + " on the line\r\n";  // bad_framing
    case 1: {                                      // bad_checksum
      std::string line = framed("PAUVN," + std::to_string(3000000000 + i) + ",2.5,1,2,0.1,1.5,0,0,0,0,0,0");
      line[line.size() - 1] = line[line.size() - 1] == '0' ? '1' : '0';
      return line + "\r\n";
    }
    case 2:
      return "$PAUVN," + n + ",2.5,1,2";  // truncated
    case 3:
      return framed("GPGGA," + n + ",4807.038,N") + "\r\n";  // unknown_sentence
    case 4:
      return framed("PAUVN," + n + ",2.5,nan,2,0.1,1.5,0,0,0,0,0,0") + "\r\n";  // non_finite
    case 5:
      return framed("PAUVN," + std::to_string(1000000000 + i) + ",2.5,1,2,0.1,1.5,0,0,0,0,0,0") + "\r\n";  // future seq
    case 6:  // a made-up tag: bad_tag with a key, future seq without
      return framed("PAUVN," + std::to_string(2000000000 + i) + ",2.5,1,2,0.1,1.5,0,0,0,0,0,0") + "*" +
             std::string(link::kTagHexDigits, 'A') + "\r\n";
    default:
      return framed("PAUVS," + n + ",2.5,1,2,7,10,0") + "\r\n";  // out_of_range
  }
}

}  // namespace auv::emulator
