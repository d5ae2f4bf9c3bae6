// Golden model of the preprocessing module (rtl/preproc.v, rtl/preproc_lane.v):
// residual, block labels, quantizer, high/low decomposition and the condensed
// per-lane stream, bit-exactly as docs/numerics.md §2-6 define them; plus a
// double-precision reference and the statistics of §8.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "specvla/params.hpp"

namespace specvla {

// Q7.8 features, N rows (tokens) x K columns (channels), row-major.
using FeatMat = Eigen::Matrix<int16_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// Real features, same shape.
using RealMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Raw register values (numerics §3-4): tz, th are u22, qm u16, qsh u5.
struct PreprocConfig {
  uint32_t tz = 0, th = 0, qm = 1, qsh = 0;
};
// Throws std::invalid_argument if a field does not fit its register width.
// With host_rules, also rejects tz > th (a host configuration error, §3); the
// RTL and quantize_residual() accept it (the zero test keeps priority).
void check_config(const PreprocConfig& cfg, bool host_rules);
// Step s = 2^SH / (M * 256) of a configuration (feature units per code; M > 0).
double quant_step(const PreprocConfig& cfg);

enum class BlockClass : uint8_t { Zero = 0, Low = 1, High = 2 };

// Stream labels (numerics §6).
inline constexpr uint8_t LABEL_LOW = 0;      // low-precision block
inline constexpr uint8_t LABEL_HI_LO = 1;    // low-bit component of a high block (unsigned)
inline constexpr uint8_t LABEL_HI_HI = 2;    // high-bit component of a high block (signed)
inline constexpr uint8_t LABEL_MARKER = 3;   // row marker (all-zero row_last block)

// The functional result of one frame: codes per element (q4 or q8, 0 in zero
// blocks), class per block, block sums.
struct QuantizedResidual {
  int rows = 0, cols = 0;  // cols = K padded to a multiple of BLOCK
  Eigen::Matrix<int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> q;    // rows x cols
  Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cls;  // rows x cols/BLOCK
  Eigen::Matrix<uint32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> sum; // rows x cols/BLOCK
  int blocks_per_row() const { return cols / param::BLOCK; }
};

// Columns after padding K to a multiple of BLOCK.
int padded_cols(int k);

// The bit-exact path of §2-5. cur and prev must have the same shape; K is padded
// with zero columns. Throws std::invalid_argument on a shape mismatch, a
// configuration that does not fit the registers, or more than 2^BIDX_W blocks per row.
QuantizedResidual quantize_residual(const FeatMat& cur, const FeatMat& prev, const PreprocConfig& cfg);

// One element of §4 (exposed for tests): rounded, shifted product before saturation.
int64_t quant_round(int32_t dx, uint32_t qm, uint32_t qsh);
// Block class of a sum (§3).
BlockClass classify(uint32_t sum, uint32_t tz, uint32_t th);

// One output beat of a lane. code[e] is the raw 4-bit field of element e.
struct Beat {
  std::array<uint8_t, param::BLOCK> code{};
  uint8_t label = 0;
  uint32_t bidx = 0;
  bool row_last = false;
  // Row within a group of rows (PE array with row accumulators, pe::group_rows()
  // and docs/arch.md "Weight reads"); 0 in the numerics §6 stream.
  uint8_t row = 0;
  bool operator==(const Beat& o) const {
    return code == o.code && label == o.label && bidx == o.bidx && row_last == o.row_last && row == o.row;
  }
  bool operator!=(const Beat& o) const { return !(*this == o); }
};
std::string to_string(const Beat& b);

// The input blocks of one lane, in order: block b of each row goes to lane
// b % lanes; row_last marks the lane's last block of a row.
struct LaneBlock {
  int row = 0;
  uint32_t bidx = 0;
  bool row_last = false;
};
std::vector<std::vector<LaneBlock>> stripe(int rows, int blocks_per_row, int lanes);

// The condensed stream of each lane exactly as rtl/preproc.v emits it (§6).
std::vector<std::vector<Beat>> condense(const QuantizedResidual& qr, int lanes);

// Inverse of condense(): rebuilds q and cls (sum is left 0) from the lanes'
// beats. Throws std::invalid_argument on a malformed stream (unknown label, a
// label 2 without its label 1, a block index outside its lane or out of order,
// a row that is not closed, beats left over).
QuantizedResidual decode(const std::vector<std::vector<Beat>>& lanes, int rows, int cols);

// ---- Double-precision reference (§8) -----------------------------------------
// §2-5 in double: dX = cur - prev on real features, S = sum |dX| compared with
// the real thresholds, codes = clamp(floor(dX / step + 0.5)) per class; rec =
// code * step (0 in zero blocks). No fixed-point conversion anywhere.
struct FloatResidual {
  RealMat dx;   // rows x cols (padded)
  RealMat sum;  // rows x blocks
  Eigen::Matrix<uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cls;
  RealMat rec;  // rows x cols
};
FloatResidual float_reference(const RealMat& cur, const RealMat& prev, double t_z, double t_h,
                              double step);

// Real value of every code of qr (q * s, 0 in zero blocks).
RealMat dequantize(const QuantizedResidual& qr, const PreprocConfig& cfg);

// Block statistics and reconstruction error vs the real residual (§8).
struct PreprocStats {
  int64_t zero = 0, low = 0, high = 0;  // block classes of the bit-exact path
  int64_t blocks() const { return zero + low + high; }
  double frac(int64_t n) const { return blocks() ? static_cast<double>(n) / blocks() : 0.0; }
  int64_t payload_beats() const { return low + 2 * high; }  // condensed beats without row markers
  double max_abs_err = 0, rms_err = 0;          // |dequantize(qr) - (cur_f - prev_f)|
  double float_max_abs_err = 0, float_rms_err = 0;  // same for the double reference
  int64_t class_disagree = 0;   // blocks whose class differs from the double reference
};
// cur_f/prev_f are the real features the fixed-point frames came from (same
// shape as the unpadded frames); t_z, t_h, step the real settings the
// configuration was encoded from.
PreprocStats stats(const QuantizedResidual& qr, const PreprocConfig& cfg, const RealMat& cur_f,
                   const RealMat& prev_f, double t_z, double t_h, double step);

}  // namespace specvla
