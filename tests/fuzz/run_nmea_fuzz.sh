#!/usr/bin/env bash
# Builds the libFuzzer target of the vehicle link parser (untagged and tagged framing, OpenSSL's
# libcrypto for the tag) with clang (address + undefined-behaviour sanitizers) and runs it for a
# bounded time. Exit 0: no crash, no sanitizer report.
#   tests/fuzz/run_nmea_fuzz.sh [SECONDS] [WORK_DIR]      (defaults: 20, a fresh temporary folder)
# Without clang++ and libFuzzer it says so and exits 77 (ctest: skipped): the bounded random-input unit test
# (bridge_protocol_test, VehicleProtocolFuzz.*) covers the same path under any compiler.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
seconds=${1:-20}
if [ -n "${2:-}" ]; then
  work=$2
else
  # A folder of our own, removed after a clean run (kept when the fuzzer found something).
  work=$(mktemp -d -t auv_nmea_fuzz.XXXXXX)
  trap 'if [ "${clean:-0}" = 1 ]; then rm -rf "$work"; fi' EXIT
fi
mkdir -p "$work/corpus"

if ! command -v clang++ >/dev/null 2>&1; then
  echo "run_nmea_fuzz: clang++ not found: skipped (the bounded random-input unit test still runs)"
  exit 77
fi
src="$repo/services/bridge"
bin="$work/nmea_fuzz"
if ! clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
     -I"$src" "$here/nmea_fuzz.cpp" "$src/vehicle_protocol.cpp" "$src/line_assembler.cpp" "$src/link_auth.cpp" \
     "$src/link_handshake.cpp" \
     -lcrypto -o "$bin" 2>"$work/build.log"; then
  if grep -q -e "fuzzer" "$work/build.log"; then
    echo "run_nmea_fuzz: this clang has no libFuzzer runtime: skipped"; cat "$work/build.log"; exit 77
  fi
  cat "$work/build.log"; exit 1
fi

# Seed corpus: one valid line of each sentence and a few malformed ones.
printf '$PAUVN,42,21,31.5,187.25,-0.10000000000000001,1.5,0.01,-0.002,0.00029999999999999997,0.0040000000000000001,0.20000000000000001,2*46\r\n' > "$work/corpus/nav"
printf '$PAUVS,42,21,31.5,10,1,177.25,-1.5707963267948966*6D\r\n' > "$work/corpus/contact"
printf '$PAUVR,42,21,0.087266462599716474,0*64\r\n' > "$work/corpus/demand"
printf '$PAUVR,42,21,nan,0*00\r\n$PAUVN,1,2\r\n' > "$work/corpus/bad"
# Tagged under the fuzz target's key (the test vector of docs/vehicle-protocol.md), and a wrong tag.
printf '$PAUVN,42,21,31.5,187.25,-0.10000000000000001,1.5,0.01,-0.002,0.00029999999999999997,0.0040000000000000001,0.20000000000000001,2*46*DE7735D6B2B37E9307863BB5A5C1A3F6CA6C28BE77CB8359C66BB65D0F12065F\r\n' > "$work/corpus/nav_tagged"
printf '$PAUVR,42,21,0.087266462599716474,0*64*8641AF031A95F3DB1B7F476E8EB0D08755827900ACB0A7B263A6EA774129C236\r\n' > "$work/corpus/demand_tagged"
printf '$PAUVR,42,21,0.087266462599716474,0*64*0000000000000000000000000000000000000000000000000000000000000000\r\n' > "$work/corpus/bad_tag"
# The handshake's test vector: the hello and answer under the key, a demand under the session key.
printf '$PAUVH,00112233445566778899AABBCCDDEEFF*76*23DDE0C74A68CA09A905A04060221E5B836B5CBCD3254CBE94BAA68D0FC7D8F8\r\n' > "$work/corpus/hello"
printf '$PAUVA,00112233445566778899AABBCCDDEEFF,FFEEDDCCBBAA99887766554433221100*53*F731382717BFB6AC2B702CD778A5F013B92D6E404C1669F5C8649CAB07BD375D\r\n' > "$work/corpus/answer"
printf '$PAUVR,42,21,0.087266462599716474,0*64*558E9DC8129D981A551B674C29806BC3E2919AEF982B1900611A672FFFE18D32\r\n' > "$work/corpus/demand_session"

echo "run_nmea_fuzz: fuzzing the sentence parser, untagged and tagged, for ${seconds} s (work folder $work)"
"$bin" -max_total_time="$seconds" -max_len=1024 -timeout=5 -print_final_stats=1 \
       -artifact_prefix="$work/" "$work/corpus" 2>"$work/fuzz.log" || { tail -n 40 "$work/fuzz.log"; exit 1; }
grep -E "^stat::number_of_executed_units|^Done" "$work/fuzz.log" || tail -n 3 "$work/fuzz.log"
echo "run_nmea_fuzz: no crash"
clean=1
