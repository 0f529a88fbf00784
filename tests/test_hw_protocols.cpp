// hw_adapter protocols, byte-exact: the golden vectors of ../shared/reference/hardware_protocols.md
// (§2.10, §2.5, §2.6) for ARCOS packets, round trips, a corrupted stream that must resynchronise on FA FB,
// odometry unwrapping; the Cricket parser on the real captures of §1.3, truncated and corrupted lines,
// command replies, CR/LF handling and a bounded line buffer.
#include <gtest/gtest.h>

#include <sstream>

#include "wsan/core/random.hpp"
#include "wsan_hw/arcos.hpp"
#include "wsan_hw/cricket.hpp"

using namespace wsan::hw;
using arcos::bytes;

namespace {
bytes hex(const std::string& s) {
  bytes b;
  std::istringstream in(s);
  std::string t;
  while (in >> t) b.push_back(std::uint8_t(std::stoul(t, nullptr, 16)));
  return b;
}
}  // namespace

TEST(Arcos, GoldenCommandVectors) {
  using namespace arcos;
  EXPECT_EQ(command_packet(SYNC0), hex("FA FB 03 00 00 00"));
  EXPECT_EQ(command_packet(SYNC1), hex("FA FB 03 01 00 01"));
  EXPECT_EQ(command_packet(SYNC2), hex("FA FB 03 02 00 02"));
  EXPECT_EQ(command_packet(OPEN, 1), hex("FA FB 06 01 3B 01 00 02 3B"));
  EXPECT_EQ(command_packet(ENABLE, 1), hex("FA FB 06 04 3B 01 00 05 3B"));
  EXPECT_EQ(command_packet(ENABLE, 0), hex("FA FB 06 04 3B 00 00 04 3B"));
  EXPECT_EQ(command_packet(VEL, 200), hex("FA FB 06 0B 3B C8 00 D3 3B"));
  EXPECT_EQ(command_packet(VEL, -200), hex("FA FB 06 0B 1B C8 00 D3 1B"));
  EXPECT_EQ(command_packet(RVEL, 30), hex("FA FB 06 15 3B 1E 00 33 3B"));
  EXPECT_EQ(command_packet(RVEL, -30), hex("FA FB 06 15 1B 1E 00 33 1B"));
  EXPECT_EQ(command_packet(SONAR, 1), hex("FA FB 06 1C 3B 01 00 1D 3B"));
  EXPECT_EQ(command_packet(SONAR, 0), hex("FA FB 06 1C 3B 00 00 1C 3B"));
  EXPECT_EQ(command_packet(STOP), hex("FA FB 03 1D 00 1D"));
  EXPECT_EQ(command_packet(ESTOP), hex("FA FB 03 37 00 37"));
  EXPECT_EQ(command_packet(SETO), hex("FA FB 03 07 00 07"));
  EXPECT_EQ(command_packet(CONFIG, 0), hex("FA FB 06 12 3B 00 00 12 3B"));
  EXPECT_EQ(command_packet(HOSTBAUD, 2), hex("FA FB 06 32 3B 02 00 34 3B"));
  EXPECT_EQ(vel2_packet(10, 10), hex("FA FB 06 20 3B 0A 0A 2A 45"));
  EXPECT_THROW(command_packet(VEL, 40000), std::invalid_argument);
  EXPECT_THROW(vel2_packet(200, 0), std::invalid_argument);
}

TEST(Arcos, Sync2ReplyAndSipGoldenVectors) {
  using namespace arcos;
  const bytes sync2 = hex("FA FB 1A 02 4D 6F 62 69 6C 65 53 69 6D 00 50 69 6F 6E 65 65 72 00 70 33 64 78 00 93 45");
  EXPECT_EQ(sync2_reply({"MobileSim", "Pioneer", "p3dx"}), sync2);
  packet_reader rd;
  std::vector<bytes> got;
  rd.feed(sync2, got);
  ASSERT_EQ(got.size(), 1u);
  const auto id = parse_sync2(got[0]);
  ASSERT_TRUE(id);
  EXPECT_EQ(id->name, "MobileSim");
  EXPECT_EQ(id->subclass, "p3dx");
  EXPECT_DOUBLE_EQ(conversion_for(id->subclass).dist_mm, 0.485);
  EXPECT_DOUBLE_EQ(conversion_for("P3DX-SH").dist_mm, 1.0);
  EXPECT_THROW(conversion_for("p3at"), std::invalid_argument);

  const bytes sipb = hex("FA FB 26 32 E8 03 D0 07 00 04 64 00 78 00 79 00 00 00 00 1F 00 00 02 00 DC 05 01 D0 07 "
                         "00 00 00 FF FF 79 00 00 32 00 6A 6B");
  got.clear();
  rd.feed(sipb, got);
  ASSERT_EQ(got.size(), 1u);
  const auto s = parse_sip(got[0]);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->xpos, 1000);
  EXPECT_EQ(s->ypos, 2000);
  EXPECT_EQ(s->thpos, 1024);
  EXPECT_EQ(s->lvel, 100);
  EXPECT_EQ(s->rvel, 120);
  EXPECT_EQ(s->battery_dv, 121);
  EXPECT_TRUE(s->motors_enabled());
  ASSERT_EQ(s->sonar.size(), 2u);
  EXPECT_EQ(s->sonar[0], (std::pair<std::uint8_t, std::uint16_t>{0, 1500}));
  EXPECT_EQ(s->sonar[1], (std::pair<std::uint8_t, std::uint16_t>{1, 2000}));
  ASSERT_TRUE(s->rotvel_decideg);
  EXPECT_EQ(*s->rotvel_decideg, 50);
  EXPECT_EQ(sip_packet(*s).size(), sipb.size());  // the emulator writes the same layout back
  EXPECT_EQ(parse_sip(bytes(got[0].begin(), got[0].begin() + 10)), std::nullopt);  // truncated
}

TEST(Arcos, CommandsRoundTripThroughTheRobotSide) {
  using namespace arcos;
  packet_reader rd;
  std::vector<bytes> got;
  for (int v : {0, 1, -1, 200, -200, 32767, -32767}) rd.feed(command_packet(VEL, v), got);
  rd.feed(command_packet(POLLING, std::string("abc")), got);
  ASSERT_EQ(got.size(), 8u);
  int k = 0;
  for (int v : {0, 1, -1, 200, -200, 32767, -32767}) {
    const auto d = decode_command(got[std::size_t(k++)]);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->cmd, VEL);
    EXPECT_EQ(d->value, v);
  }
  EXPECT_EQ(decode_command(got[7])->text, "abc");
  // VEL2 with a negative combined value: the signed 16-bit value is rebuilt first, then split.
  got.clear();
  rd.feed(vel2_packet(-5, 7), got);
  const auto d = decode_command(got[0]);
  const std::int16_t v = std::int16_t(d->value);
  EXPECT_EQ(std::int8_t(std::uint16_t(v) >> 8), -5);
  EXPECT_EQ(std::int8_t(std::uint16_t(v) & 0xFF), 7);
}

TEST(Arcos, CorruptedStreamsResynchroniseOnTheHeader) {
  using namespace arcos;
  wsan::rng r(7);
  std::size_t sent = 0;
  bytes stream;
  for (int k = 0; k < 200; ++k) {
    const bytes p = command_packet(VEL, int(r.below(2000)) - 1000);
    if (r.bernoulli(0.2)) {  // garbage between packets, including stray FA and FA FB pairs
      for (int j = 0; j < 5; ++j) stream.push_back(std::uint8_t(r.below(256)));
      stream.push_back(0xFA);
    }
    bytes q = p;
    const bool corrupt = r.bernoulli(0.1);
    if (corrupt) q[3 + r.below(q.size() - 3)] ^= 0x5A;  // a flipped payload or checksum byte
    stream.insert(stream.end(), q.begin(), q.end());
    sent += !corrupt;
  }
  packet_reader rd;
  std::vector<bytes> got;
  rd.feed(stream, got);
  for (const auto& g : got) EXPECT_TRUE(decode_command(g)) << "a packet that passed the checksum must be well formed";
  EXPECT_GE(got.size() + 2, sent);  // garbage may swallow a header now and then, never many packets
  EXPECT_GT(rd.statistics().bad_checksum, 0u);
  std::printf("[ arcos ] %zu intact packets sent, %zu received; %zu bad checksums, %zu bytes skipped\n", sent, got.size(),
              rd.statistics().bad_checksum, rd.statistics().skipped_bytes);
}

TEST(Arcos, OdometryUnwrapsFifteenBitCounters) {
  using namespace arcos;
  odometry od(conversion_for("p3dx-sh"));
  sip s;
  s.xpos = 0x7F00;
  od.update(s);
  EXPECT_DOUBLE_EQ(od.x_mm(), double(0x7F00));
  s.xpos = 0x0100;  // wrapped past 0x7FFF: +0x200 mm
  od.update(s);
  EXPECT_DOUBLE_EQ(od.x_mm(), double(0x7F00 + 0x200));
  s.xpos = std::int16_t(0x7F80);  // back again: -0x180
  od.update(s);
  EXPECT_DOUBLE_EQ(od.x_mm(), double(0x7F00 + 0x200 - 0x180));
  s.thpos = 1024;
  od.update(s);
  EXPECT_NEAR(od.heading_rad(), 1.5708, 1e-3);
}

TEST(Cricket, RealCapturesAndTheirBrokenLines) {
  using namespace cricket;
  const std::string stream =
      "VR=2.0,ID=1:5e:3c:3c:a:0:0:ba,SP=MIT-0,DB=14,DR=423,TM=1045,TS=207040\r\n"
      "VR=2.0,ID=01:25:61:61:0b:00:00:42,SP=ship,DB=55,DR=1676,TM=2034,TS=22528\n"
      "VR=2.0,ID=01:4c:61:61:0b:00:00:1f,SP=dock,TS=5132096\r"   // RF heard, no ultrasound
      "VR=2.0,ID=01:4c:61:61:0b:00:00:1f,SP=\n"                 // truncated
      "VR=2.0,ID=01:4c:61:61:0b:00:00:1f,S\n"                   // truncated mid-key
      "VR=2.0,ID=01:4c:61:61:0b:00:00:1f,SP=dock,DB\n"          // key without value
      "VR=2.0,ID=01:4c:61:zz:0b:00:00:1f,SP=dock,DB=5\n"        // corrupted id
      "UL 40000\r\n"                                             // a command reply
      "Cricket configuration:\r\nMode: Listener\r\n"            // the CF block
      "\x01\x7f garbage\n"
      "VR=2.0,ID=01:25:61:61:0b:00:00:42,SP=ship,DB=110,DR=3320,TM=3534,TS=5134944   \n";
  line_parser p;
  std::vector<reading> got;
  std::vector<std::string> replies;
  p.feed(stream, got, &replies);
  ASSERT_EQ(got.size(), 7u);
  EXPECT_EQ(got[0].beacon, 0x015e3c3c0a0000baULL);
  EXPECT_EQ(got[0].distance, 14);
  EXPECT_EQ(got[0].duration, 423);
  EXPECT_EQ(got[1].space, "ship");
  EXPECT_FALSE(got[2].has_range());
  EXPECT_EQ(got[2].time, 5132096);
  EXPECT_FALSE(got[3].has_range());  // "SP=" truncated
  EXPECT_FALSE(got[5].distance);     // "DB" without a value
  EXPECT_EQ(got[6].distance, 110);   // trailing spaces trimmed
  EXPECT_EQ(replies, std::vector<std::string>{"UL 40000"});
  const auto& st = p.statistics();
  EXPECT_EQ(st.readings, 7u);
  EXPECT_EQ(st.ranged, 3u);
  EXPECT_EQ(st.replies, 1u);
  EXPECT_EQ(st.config, 2u);
  EXPECT_EQ(st.garbage, 2u);  // the corrupted id and the control bytes
  EXPECT_EQ(command('P', "UL", "40000"), "P UL 40000\r");
  EXPECT_EQ(command('X', "UL"), "");
}

TEST(Cricket, RandomBytesNeverCrashAndLinesStayBounded) {
  using namespace cricket;
  wsan::rng r(11);
  line_parser p(64);
  std::vector<reading> got;
  std::string s;
  for (int k = 0; k < 100000; ++k) s.push_back(char(r.below(256)));
  s += std::string(1000, 'x') + "\n";  // an endless line is cut
  p.feed(s, got);
  EXPECT_GE(p.statistics().overlong, 1u);
  EXPECT_EQ(p.statistics().readings, got.size());
}
