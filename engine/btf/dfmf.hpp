// Bonn binary BTFs (UBO2014 `.btf`, DFMF: per-channel factorisation S, U, SxV): the signature table
// of the Bonn family, a streaming reader (DfmfSource) and a lossless writer (DfmfWriter).
// Byte layout: docs/input-formats.md; choices (row order, cosine_flag, angle snapping): docs/formats-notes.md.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "btf/dataset.hpp"

namespace vkbtf {

// A signature of the Bonn BTF family: `!DFMF08FCR`, `!PVF06FC`, ... (`legacy` for the PVF magic 301074).
struct BonnSignature {
  std::string text;    // the signature as in the file ("!DFMF08FCR"; "301074" for the legacy magic)
  std::string family;  // "DFMF", "FMF", "PVF", "BDIF"
  std::string what;    // "a DFMF file", "a PVF file", ...
};

// The longest known signature the bytes start with, or nullopt.
[[nodiscard]] std::optional<BonnSignature> match_bonn_signature(const std::uint8_t* data, std::size_t size);

// Header facts of an open DFMF file.
struct DfmfHeader {
  std::string signature;
  std::uint32_t version = 0;
  std::array<float, 3> rgb_scale{1, 1, 1};
  float ppmm = 0;  // pixels per millimetre of the sample, as stored (0 or invalid: unknown)
  bool cosine_flag = false;
  std::vector<std::string> channel_names;
  std::uint32_t components = 0;  // the header's nComponents
  int color_model = 0;           // 0: channels are R, G, B; 11: Ylog, U/Y, V/Y
  std::vector<std::uint32_t> channel_k;
  std::vector<int> channel_scalar_size;
};

// Reads a DFMF file through a memory map. The constructor parses and validates the whole header
// and every declared size against the file length (before allocating anything), checks S and SxV
// for NaN/Inf and keeps SxV in memory; read_view(v) decodes only view v, reading its U rows:
//   c_ch(l, v, x, y) = Σ_k U_ch[v·nL + l][k] · SxV_ch[(H−1−y)·W + x][k]
// (S is already inside SxV; file texel rows are stored bottom-up), then the colour model, rgb_scale
// and, when cosine_flag is set, × cos θ_light. Every problem is a vkbtf::Error "PATH: ...".
class DfmfSource : public BtfSource {
 public:
  explicit DfmfSource(const std::filesystem::path& file);
  ~DfmfSource() override;
  DfmfSource(const DfmfSource&) = delete;
  DfmfSource& operator=(const DfmfSource&) = delete;

  [[nodiscard]] const BtfInfo& info() const override;
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override;
  // One image, decoding only its U rows.
  [[nodiscard]] Image read_image(std::size_t view, std::size_t light) override;
  [[nodiscard]] const DfmfHeader& header() const;
  [[nodiscard]] bool concurrent_reads() const override { return true; }  // a memory-mapped file

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a lossless full-rank DFMF (`!DFMF08FC`, meta version 4, colour model 0, float scalars,
// rgb_scale 1, cosine_flag 0): k = min(rows, cols) with an identity factor on the smaller side, so
// the reader reproduces every float exactly. The file (header + 3 × (S, U, SxV)) is pre-sized in an
// AtomicOutput temporary and memory-mapped; views may arrive in any order; finish() requires every
// view and commits. Size: about 12 · min(nV·nL, W·H) · (nV·nL + W·H) bytes.
class DfmfWriter : public BtfSink {
 public:
  DfmfWriter(std::filesystem::path file, BtfInfo info);
  ~DfmfWriter() override;
  DfmfWriter(const DfmfWriter&) = delete;
  DfmfWriter& operator=(const DfmfWriter&) = delete;

  void write_view(std::size_t view, const std::vector<Image>& images) override;
  void finish() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vkbtf
