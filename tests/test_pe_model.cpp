// Golden model of the PE array (specvla/pe_array.hpp) against the plain int64
// product, the label rules of numerics §7, input validation, and properties of
// the analytic cycle model (the cycle-exact check against the RTL is in
// test_pe_array.cpp).
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "pe_stream.hpp"
#include "specvla/pe_array.hpp"
#include "specvla/preproc.hpp"
#include "tb_bits.hpp"
#include "tb_seeds.hpp"

using namespace specvla;
using namespace specvla::pe;
using namespace specvla::pe::tb;

namespace {

ArrayConfig small_cfg(int lines, int pes, int depth = 8) {
  ArrayConfig c;
  c.lines = lines;
  c.pe_per_line = pes;
  c.res_depth = depth;
  return c;
}

// A small layer of random shape (up to max_rows rows, 20 blocks, max_cols
// columns) and random block mix.
LayerGen varied_gen(std::mt19937_64& rng, int max_rows, int max_cols) {
  LayerGen g;
  g.rows = 1 + static_cast<int>(rng() % max_rows);
  g.k_blocks = 1 + static_cast<int>(rng() % 20);
  g.cols = 1 + static_cast<int>(rng() % max_cols);
  g.zero = (rng() % 100) / 100.0;
  g.low = (1 - g.zero) * ((rng() % 100) / 100.0);
  return g;
}

TEST(PeModel, BeatTermFollowsLabels) {
  WeightMat w = WeightMat::Zero(param::BLOCK, 1);
  w(0, 0) = 3;
  w(1, 0) = -32768;
  Beat b;
  b.code[0] = 0xF;  // sext -1, zext 15
  b.code[1] = 0x8;  // sext -8, zext 8
  b.label = LABEL_LOW;
  EXPECT_EQ(beat_term(b, w, 0), 3 * -1 + -32768 * -8);
  b.label = LABEL_HI_LO;
  EXPECT_EQ(beat_term(b, w, 0), 3 * 15 + -32768 * 8);
  b.label = LABEL_HI_HI;
  EXPECT_EQ(beat_term(b, w, 0), (3 * -1 + -32768 * -8) * 16);
  b.label = LABEL_MARKER;
  EXPECT_EQ(beat_term(b, w, 0), 0);
}

TEST(PeModel, WrapIsTwosComplement) {
  EXPECT_EQ(wrap(int64_t{1} << 39, 40), -(int64_t{1} << 39));
  EXPECT_EQ(wrap((int64_t{1} << 39) - 1, 40), (int64_t{1} << 39) - 1);
  EXPECT_EQ(wrap(-1, 40), -1);
  EXPECT_EQ(wrap(int64_t{1} << 40, 40), 0);
}

// Model == plain q * W on random layers of several configurations.
TEST(PeModel, MatchesPlainProduct) {
  for (uint64_t seed : specvla::tb::seeds(1, 200)) {
    std::mt19937_64 rng(seed);
    const ArrayConfig cfg = small_cfg(1 + static_cast<int>(seed % 8), 1 + static_cast<int>(seed % 5) * 7);
    LayerGen g;
    g.rows = 1 + static_cast<int>(rng() % 12);
    g.k_blocks = 1 + static_cast<int>(rng() % 20);
    g.cols = 1 + static_cast<int>(rng() % 40);
    g.zero = (rng() % 100) / 100.0;
    g.low = (1 - g.zero) * ((rng() % 100) / 100.0);
    const Layer ly = random_layer(rng, g);
    const OutMat got = layer_output(streams_of(ly, cfg.lines), ly.w, ly.shape, cfg);
    const OutMat want = plain_product(ly);
    ASSERT_TRUE(got == want) << "seed " << seed << " (replay: SPECVLA_SEED=" << seed << ")";
  }
}

// The same on streams produced by the preprocessing model's condense().
TEST(PeModel, MatchesPlainProductOnCondenseStreams) {
  for (uint64_t seed : specvla::tb::seeds(500, 40)) {
    std::mt19937_64 rng(seed);
    LayerGen g;
    g.rows = 1 + static_cast<int>(rng() % 9);
    g.k_blocks = 1 + static_cast<int>(rng() % 20);
    g.cols = 1 + static_cast<int>(rng() % 9);
    const Layer ly = random_layer(rng, g);
    QuantizedResidual qr;
    qr.rows = g.rows;
    qr.cols = g.k_blocks * param::BLOCK;
    qr.q = ly.q;
    qr.cls = ly.cls;  // kZero/kLow/kHigh have the BlockClass values
    qr.sum = decltype(qr.sum)::Zero(g.rows, g.k_blocks);
    const ArrayConfig cfg = small_cfg(1 + static_cast<int>(seed % 8), 4);
    const Streams st = condense(qr, cfg.lines);
    ASSERT_EQ(st, streams_of(ly, cfg.lines)) << "seed " << seed;
    EXPECT_TRUE(layer_output(st, ly.w, ly.shape, cfg) == plain_product(ly)) << "seed " << seed;
  }
}

// ride_row_ends() of the §6 streams is the independently written ridden form;
// it has markers only in empty lane rows, and neither the row-end form nor
// lane rotation changes the result.
TEST(PeModel, RiddenRowEndsAndRotation) {
  for (uint64_t seed : specvla::tb::seeds(700, 100)) {
    std::mt19937_64 rng(seed);
    const Layer ly = random_layer(rng, varied_gen(rng, 9, 30));
    ArrayConfig cfg = small_cfg(1 + static_cast<int>(seed % 8), 1 + static_cast<int>(seed % 9));
    const Streams marked = streams_of(ly, cfg.lines), ridden = streams_of(ly, cfg.lines, RowEnd::Ride);
    ASSERT_EQ(ride_row_ends(marked), ridden) << "seed " << seed;
    for (size_t l = 0; l < ridden.size(); ++l) {
      size_t rows = 0, markers = 0;
      for (const Beat& b : ridden[l]) {
        rows += b.row_last;
        markers += b.label == LABEL_MARKER;
      }
      // A marker is a whole row of the lane: it follows a row end (or opens the stream).
      for (size_t j = 0; j < ridden[l].size(); ++j)
        if (ridden[l][j].label == LABEL_MARKER) {
          ASSERT_TRUE(j == 0 || ridden[l][j - 1].row_last) << "seed " << seed;
        }
      ASSERT_LE(markers, rows);
    }
    const OutMat want = plain_product(ly);
    EXPECT_TRUE(layer_output(ridden, ly.w, ly.shape, cfg) == want) << "seed " << seed;
    cfg.rotate = true;
    EXPECT_TRUE(layer_output(ridden, ly.w, ly.shape, cfg) == want) << "seed " << seed;
    const CycleReport r = cycles(ridden, ly.shape, cfg);
    EXPECT_GE(r.cycles, r.lower_bound()) << "seed " << seed;
    // Ridden streams drop markers only: same payload, fewer beats.
    const CycleReport rm = cycles(marked, ly.shape, cfg);
    EXPECT_EQ(r.payload_beats, rm.payload_beats) << "seed " << seed;
    int64_t dropped = 0;
    for (size_t l = 0; l < marked.size(); ++l) dropped += static_cast<int64_t>(marked[l].size() - ridden[l].size());
    EXPECT_EQ(rm.beats_total - r.beats_total, dropped * tiles(ly.shape, cfg))
        << "seed " << seed;
  }
  // Rotation: line l gets lane (l + t) mod lines, so with as many tiles as
  // lines every line carries every lane once and the lines are balanced.
  std::mt19937_64 rng(4);
  LayerGen g;
  g.rows = 40; g.k_blocks = 4; g.cols = 4 * 8;
  const Layer ly = random_layer(rng, g);
  ArrayConfig cfg = small_cfg(4, 8, 64);
  const Streams st = streams_of(ly, 4, RowEnd::Ride);
  cfg.rotate = true;
  const CycleReport r = cycles(st, ly.shape, cfg);
  EXPECT_EQ(r.beats_max * 4, r.beats_total);
  EXPECT_EQ(lane_of(3, 1, ly.shape, cfg), 0);
  LayerShape two = ly.shape;
  two.k_blocks = 2;  // two active lines: rotation among them only
  EXPECT_EQ(lane_of(1, 3, two, cfg), 0);
}

// Row groups (row_accs = R > 1): the grouped stream computes the plain
// product, each group is block-major with one row_last, the weight reads are
// the distinct (run of equal) bidx values, and R = 1 leaves the stream and
// every figure unchanged.
TEST(PeModel, RowGroups) {
  for (uint64_t seed : specvla::tb::seeds(900, 100)) {
    std::mt19937_64 rng(seed);
    const Layer ly = random_layer(rng, varied_gen(rng, 19, 20));
    ArrayConfig cfg = small_cfg(1 + static_cast<int>(seed % 8), 1 + static_cast<int>(seed % 9), 16);
    cfg.rotate = (seed >> 3) & 1;
    const Streams rowm = streams_of(ly, cfg.lines, (seed & 1) ? RowEnd::Ride : RowEnd::Marker);
    ASSERT_EQ(group_rows(rowm, 1), ride_row_ends(rowm)) << "seed " << seed;
    const CycleReport r1 = cycles(rowm, ly.shape, cfg);
    EXPECT_EQ(r1.weight_reads, r1.payload_beats) << "seed " << seed;
    const OutMat want = plain_product(ly);
    for (int r : {2, 4, 8, 16}) {
      ArrayConfig c = cfg;
      c.row_accs = r;
      const Streams st = group_rows(rowm, r);
      EXPECT_TRUE(layer_output(st, ly.w, ly.shape, c) == want) << "seed " << seed << " R " << r;
      for (const auto& lane : st) {
        int ends = 0;
        for (size_t j = 0; j < lane.size(); ++j) {
          ends += lane[j].row_last;
          ASSERT_LT(lane[j].row, r);
          if (j > 0 && !lane[j - 1].row_last && lane[j].label != LABEL_MARKER) {  // block-major in a group
            ASSERT_LE(lane[j - 1].bidx, lane[j].bidx) << "seed " << seed;
          }
        }
        if (!lane.empty()) {
          EXPECT_EQ(ends, groups(ly.shape, c)) << "seed " << seed;
        }
      }
      const CycleReport rr = cycles(st, ly.shape, c);
      EXPECT_EQ(rr.payload_beats, r1.payload_beats) << "seed " << seed;
      EXPECT_LE(rr.weight_reads, r1.weight_reads) << "seed " << seed;
      EXPECT_EQ(rr.rows_out, result_rows(ly.shape, c));
      EXPECT_GE(rr.cycles, rr.lower_bound()) << "seed " << seed;
    }
  }
  // Four rows of one lane, every block low: R = 4 reads each block once.
  std::mt19937_64 rng(6);
  LayerGen g;
  g.rows = 4; g.k_blocks = 3; g.cols = 2; g.zero = 0; g.low = 1; g.zero_row = 0; g.high_row = 0;
  const Layer ly = random_layer(rng, g);
  ArrayConfig c = small_cfg(1, 2, 4);
  c.row_accs = 4;
  const CycleReport r = cycles(group_rows(streams_of(ly, 1), 4), ly.shape, c);
  EXPECT_EQ(r.payload_beats, 12);
  EXPECT_EQ(r.weight_reads, 3);
  c.res_depth = 6;  // not a multiple of row_accs
  EXPECT_THROW(c.check(), std::invalid_argument);
}

TEST(PeModel, RejectsMalformedStreams) {
  std::mt19937_64 rng(3);
  LayerGen g;
  g.rows = 2; g.k_blocks = 4; g.cols = 3;
  const Layer ly = random_layer(rng, g);
  const ArrayConfig cfg = small_cfg(2, 4);
  const Streams good = streams_of(ly, 2);
  EXPECT_NO_THROW(layer_output(good, ly.w, ly.shape, cfg));
  EXPECT_THROW(layer_output(streams_of(ly, 3), ly.w, ly.shape, cfg), std::invalid_argument);  // 3 streams
  Streams s = good;
  s[0].pop_back();  // last row not closed
  EXPECT_THROW(layer_output(s, ly.w, ly.shape, cfg), std::invalid_argument);
  s = good;
  s[1].back().label = 4;
  EXPECT_THROW(layer_output(s, ly.w, ly.shape, cfg), std::invalid_argument);
  s = good;
  s[0].front().row_last = false;
  s[0].front().label = LABEL_MARKER;
  EXPECT_THROW(layer_output(s, ly.w, ly.shape, cfg), std::invalid_argument);
  s = good;
  s[0].front().label = LABEL_LOW;
  s[0].front().bidx = 4;
  EXPECT_THROW(layer_output(s, ly.w, ly.shape, cfg), std::invalid_argument);
  EXPECT_THROW(layer_output(good, WeightMat::Zero(4 * param::BLOCK, 2), ly.shape, cfg), std::invalid_argument);
  LayerShape one = ly.shape;
  one.k_blocks = 1;  // only line 0 may have beats
  EXPECT_THROW(cycles(good, one, cfg), std::invalid_argument);
  ArrayConfig bad = cfg;
  bad.g = 16;
  EXPECT_THROW(layer_output(good, ly.w, ly.shape, bad), std::invalid_argument);
}

// Hand-computed: one line, P PEs, a single one-beat row: accepted in cycle 0,
// in the last PE's FIFO in cycle P + 2, popped then, output handshake in cycle
// P + 3, so P + 4 cycles.
TEST(PeModel, CyclesOfOneBeat) {
  for (int p : {1, 4, 32}) {
    Streams st(1);
    Beat b;
    b.row_last = true;
    st[0].push_back(b);
    const CycleReport r = cycles(st, LayerShape{1, 1, p}, small_cfg(1, p));
    EXPECT_EQ(r.cycles, p + 4);
    EXPECT_EQ(r.lower_bound(), r.cycles);
    EXPECT_EQ(r.useful_macs, int64_t{param::BLOCK} * p);
  }
}

// Properties: never below the lower bound; a perfectly balanced stream (every
// lane the same beats per row) reaches it; a depth-1 FIFO with rows shorter
// than the line serializes rows.
TEST(PeModel, CyclesBoundsAndBalance) {
  for (uint64_t seed : specvla::tb::seeds(10, 100)) {
    std::mt19937_64 rng(seed);
    const ArrayConfig cfg = small_cfg(1 + static_cast<int>(seed % 8), 1 + static_cast<int>(seed % 33),
                                      1 + static_cast<int>(seed % 9));
    LayerGen g;
    g.rows = 1 + static_cast<int>(rng() % 30);
    g.k_blocks = 1 + static_cast<int>(rng() % 40);
    g.cols = 1 + static_cast<int>(rng() % 70);
    const Layer ly = random_layer(rng, g);
    const CycleReport r = cycles(streams_of(ly, cfg.lines), ly.shape, cfg);
    EXPECT_GE(r.cycles, r.lower_bound()) << "seed " << seed;
    EXPECT_LE(r.utilization(cfg), 1.0);
  }
  // All-low rows, k_blocks a multiple of lines: every line 4 beats per row.
  LayerGen g;
  g.rows = 50; g.k_blocks = 16; g.cols = 64; g.zero = 0; g.low = 1; g.zero_row = 0; g.high_row = 0;
  std::mt19937_64 rng(1);
  const Layer ly = random_layer(rng, g);
  // Depth 16 covers the P + 3 cycles a row spends between admission and pop.
  const ArrayConfig cfg = small_cfg(4, 32, 16);
  const CycleReport r = cycles(streams_of(ly, 4), ly.shape, cfg);
  EXPECT_EQ(r.beats_max, 2 * 50 * 4);
  EXPECT_EQ(r.cycles, r.lower_bound());
  EXPECT_DOUBLE_EQ(r.utilization(cfg), static_cast<double>(r.beats_max) / r.cycles);
  // Depth 1: a row may only enter when the previous one has left the line, so
  // every row costs at least P + 3 cycles.
  const ArrayConfig d1 = small_cfg(4, 32, 1);
  EXPECT_GE(cycles(streams_of(ly, 4), ly.shape, d1).cycles, int64_t{2} * 50 * (32 + 3));
}

// The harnesses' word-wise port access against a bit-by-bit reference, at
// every offset and width on a 4-word bus.
TEST(TbBits, WordAccessMatchesBitwise) {
  std::mt19937_64 rng(11);
  for (int off = 0; off < 64; ++off)
    for (int width = 1; width <= 64; ++width) {
      uint32_t bus[4], ref[4];
      for (int i = 0; i < 4; ++i) bus[i] = ref[i] = static_cast<uint32_t>(rng());
      const uint64_t v = rng();
      specvla::tb::set_bits(bus, off, width, v);
      for (int i = 0; i < width; ++i) {
        const int b = off + i;
        ref[b / 32] = (ref[b / 32] & ~(uint32_t{1} << (b % 32))) | (static_cast<uint32_t>((v >> i) & 1) << (b % 32));
      }
      for (int i = 0; i < 4; ++i) ASSERT_EQ(bus[i], ref[i]) << "off " << off << " width " << width;
      const uint64_t want = width == 64 ? v : (v & ((uint64_t{1} << width) - 1));
      ASSERT_EQ(specvla::tb::get_bits(bus, off, width), want) << "off " << off << " width " << width;
    }
}

}  // namespace
