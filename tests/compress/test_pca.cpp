// Per-view PCA: exactness at C = L − 1, error = eigenvalue tail, PCA identities of the stored
// basis and weights, eigenvalues against an independent SVD, dropped components, bad C.
#include <catch2/catch.hpp>

#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "compress/compressed_file.hpp"
#include "compress/pca.hpp"
#include "core/error.hpp"
#include "support.hpp"
#include "synthetic_btf.hpp"

using namespace vkbtf;
using vkbtf::test::SyntheticBtf;
using vkbtf::test::SyntheticOptions;

namespace {

CompressOptions cpu_options(int c, Storage s) {
  CompressOptions o;
  o.components = c;
  o.storage = s;
  o.backend = gpu::ComputeBackend::Cpu;
  return o;
}

CompressReport compress_to_scratch(SyntheticBtf& btf, const CompressOptions& o) {
  vkbtf::test::ScratchDir dir("pca");
  return compress_btf_to_file(btf, o, dir / "out.exr");
}

}  // namespace

TEST_CASE("pca: C = L-1 reconstructs exactly up to the storage rounding", "[compress]") {
  SyntheticBtf btf;
  const int l = static_cast<int>(btf.info().lights.size());
  SECTION("float storage") {
    const CompressReport r = compress_to_scratch(btf, cpu_options(l - 1, Storage::Float));
    CHECK(r.relative_error < 1e-6);
    CHECK(r.predicted_relative_error < 1e-6);
    CHECK(r.dropped_components == 0);
  }
  SECTION("half storage") {
    // Each stored value carries a relative rounding error ≤ 2^-11 (half has 10 mantissa bits):
    // the mean contributes ≤ 2^-11 ‖M‖ and the C basis vectors ≤ 2^-11 Σ_k |β_lk| ≤ 2^-11 √C ‖x'_l‖,
    // so the global relative error is at most 2^-11 (1 + √C). Above float's rounding, it shows half was used.
    const CompressReport r = compress_to_scratch(btf, cpu_options(l - 1, Storage::Half));
    const double bound = std::ldexp(1.0, -11) * (1.0 + std::sqrt(l - 1.0));
    CHECK(r.relative_error < bound);
    CHECK(r.relative_error > 1e-6);
  }
}

TEST_CASE("pca: measured relative error equals the eigenvalue-tail prediction within 1 %", "[compress]") {
  SyntheticOptions so;
  so.noise = 0.05;
  SyntheticBtf btf(so);
  const int l = static_cast<int>(btf.info().lights.size());
  for (int c : {1, 2, 4, 7, l - 2}) {
    const CompressReport r = compress_to_scratch(btf, cpu_options(c, Storage::Float));
    INFO("C = " << c << ": measured " << r.relative_error << ", predicted " << r.predicted_relative_error);
    REQUIRE(r.predicted_relative_error > 1e-4);
    CHECK(std::abs(r.relative_error / r.predicted_relative_error - 1.0) < 0.01);
  }
  // More components, less error.
  CHECK(compress_to_scratch(btf, cpu_options(2, Storage::Float)).relative_error <
        compress_to_scratch(btf, cpu_options(1, Storage::Float)).relative_error);
}

TEST_CASE("pca: stored basis is orthonormal with the sign rule, weights are centred and uncorrelated", "[compress]") {
  SyntheticBtf btf;
  const int c = 5;
  const std::vector<Image> images = btf.read_view(1);
  const ViewPca pca = pca_view(images, cpu_options(c, Storage::Float), "synthetic");
  const std::size_t p = pca.mean.size();
  const std::size_t l = images.size();
  REQUIRE(pca.eigen.size() == p * c);
  REQUIRE(pca.weights.size() == l * c);
  for (int j = 0; j < c; ++j) {
    double sum = 0;
    for (std::size_t i = 0; i < p; ++i) sum += pca.eigen[j * p + i];
    CHECK(sum > 0);  // sign rule
    for (int k = 0; k < c; ++k) {
      double dot = 0;
      for (std::size_t i = 0; i < p; ++i) dot += double(pca.eigen[j * p + i]) * pca.eigen[k * p + i];
      CHECK(dot == Approx(j == k ? 1.0 : 0.0).margin(1e-5));
      // Σ_l β_lj β_lk = λ_j δ_jk and Σ_l β_lk = 0 for the PCA of centred data.
      double bb = 0, bsum = 0;
      for (std::size_t li = 0; li < l; ++li) {
        bb += double(pca.weights[li * c + j]) * pca.weights[li * c + k];
        bsum += pca.weights[li * c + k];
      }
      CHECK(bb == Approx(j == k ? pca.eigenvalues[j] : 0.0).margin(1e-5 * pca.eigenvalues[0]));
      CHECK(std::abs(bsum) < 1e-5 * std::sqrt(pca.eigenvalues[0]));
    }
  }
  // Eigenvalues descending and equal to the squared singular values of the centred data
  // (computed here independently, by SVD of the P × L matrix).
  Eigen::MatrixXd x(p, l);
  for (std::size_t li = 0; li < l; ++li)
    for (std::size_t i = 0; i < p; ++i) x(i, li) = images[li].rgb[i];
  const Eigen::VectorXd mean = x.rowwise().mean();
  x.colwise() -= mean;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(x).singularValues();
  REQUIRE(pca.eigenvalues.size() == l);
  for (std::size_t j = 0; j + 1 < l; ++j) {
    CHECK(pca.eigenvalues[j] >= pca.eigenvalues[j + 1]);
    CHECK(pca.eigenvalues[j] == Approx(sv(j) * sv(j)).epsilon(1e-6).margin(1e-9 * pca.eigenvalues[0]));
  }
  CHECK(pca.eigenvalues[l - 1] < 1e-9 * pca.eigenvalues[0]);  // centred data has rank ≤ L − 1
}

TEST_CASE("pca: components below 1e-7 lambda_1 are dropped and reported", "[compress]") {
  SyntheticOptions so;
  so.noise = 0;
  so.textures = 2;  // the centred data has rank 2 (base texture is constant over lights)
  SyntheticBtf btf(so);
  const std::size_t views = btf.info().views.size();
  const CompressReport r = compress_to_scratch(btf, cpu_options(5, Storage::Float));
  CHECK(r.dropped_components == 3 * views);
  CHECK(r.relative_error < 1e-6);  // rank 2 is represented exactly by the 2 kept components
  const ViewPca pca = pca_view(btf.read_view(0), cpu_options(5, Storage::Float), "synthetic");
  CHECK(pca.dropped == 3);
  const std::size_t p = pca.mean.size();
  for (int k = 2; k < 5; ++k) {
    for (std::size_t i = 0; i < p; ++i) REQUIRE(pca.eigen[k * p + i] == 0.0f);
    for (int l = 0; l < pca.lights; ++l) REQUIRE(pca.weights[l * 5 + k] == 0.0f);
  }
}

TEST_CASE("pca: C = 0 and C >= L are errors, and nothing is written", "[compress]") {
  SyntheticBtf btf;
  vkbtf::test::ScratchDir dir("pca-bad-c");
  for (int c : {0, -1, 13, 14}) {
    INFO("C = " << c);
    try {
      (void)compress_btf_to_file(btf, cpu_options(c, Storage::Float), dir / "out.exr");
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(std::string(e.what()).find("components must be in 1..12 (L = 13)") != std::string::npos);
    }
    CHECK(std::filesystem::is_empty(dir.path()));
  }
  CHECK(btf.reads() == 0);
}

TEST_CASE("pca: the report's sizes, ratios and JSON", "[compress]") {
  SyntheticBtf btf;
  const CompressReport r = compress_to_scratch(btf, cpu_options(3, Storage::Half));
  const std::size_t p = 16 * 12 * 3;
  CHECK(r.views == 3);
  CHECK(r.lights == 13);
  CHECK(r.stored_bytes == 3 * 4 * p * 2 + 3 * 13 * 3 * 4);
  CHECK(r.raw_bytes == 3 * 13 * p * 2);
  CHECK(r.ratio == Approx(double(r.stored_bytes) / r.raw_bytes));
  CHECK(r.paper_ratio == Approx(3.0 / 13.0));
  CHECK(r.file_bytes > r.stored_bytes);
  CHECK(r.rmse_linear_max >= r.rmse_linear_mean);
  CHECK(r.psnr_srgb_min <= r.psnr_srgb_mean);
  CHECK(r.psnr_srgb_mean > 20);
  const std::string json = r.to_json();
  for (const char* key :
       {"\"components\"", "\"relative_error\"", "\"predicted_relative_error\"", "\"rmse_linear_mean\"",
        "\"psnr_srgb_min\"", "\"stored_bytes\"", "\"ratio\"", "\"dropped_components\"", "\"project\""})
    CHECK(json.find(key) != std::string::npos);
  CHECK(r.to_table().find("relative error") != std::string::npos);
}

TEST_CASE("pca: reading ahead gives the same file and report, and a failed read still fails cleanly", "[compress]") {
  vkbtf::test::ScratchDir dir("pca-read-ahead");
  SyntheticOptions so;
  so.views = make_ring_set("test5", {{0, 1}, {30, 2}, {60, 2}});
  SyntheticBtf btf(so);
  const std::thread::id caller = std::this_thread::get_id();
  CompressOptions o = cpu_options(4, Storage::Half);
  CHECK(o.read_ahead);  // on by default, used where the source allows it
  // A source that forbids reads from another thread is read on the calling thread only.
  REQUIRE_FALSE(btf.concurrent_reads());
  const CompressReport plain = compress_btf_to_file(btf, o, dir / "plain.exr");
  CHECK(btf.reader_threads() == std::set<std::thread::id>{caller});
  // One that allows them is read ahead, on another thread; the results are byte-identical.
  btf.allow_concurrent_reads(true);
  btf.clear_reader_threads();
  const CompressReport ahead = compress_btf_to_file(btf, o, dir / "ahead.exr");
  REQUIRE(btf.reader_threads().size() >= 1);
  CHECK(btf.reader_threads().count(caller) == 0);
  // read_ahead = false overrides: the calling thread again.
  CompressOptions off = o;
  off.read_ahead = false;
  btf.clear_reader_threads();
  const CompressReport not_ahead = compress_btf_to_file(btf, off, dir / "not-ahead.exr");
  CHECK(btf.reader_threads() == std::set<std::thread::id>{caller});
  CHECK(vkbtf::test::read_bytes(dir / "not-ahead.exr") == vkbtf::test::read_bytes(dir / "plain.exr"));
  CHECK(not_ahead.relative_error == plain.relative_error);
  CHECK(btf.reads() == 15);  // every view read exactly once per compression
  CHECK(ahead.relative_error == plain.relative_error);
  CHECK(ahead.psnr_srgb_min == plain.psnr_srgb_min);
  CHECK(vkbtf::test::read_bytes(dir / "ahead.exr") == vkbtf::test::read_bytes(dir / "plain.exr"));
  for (int fail : {0, 2, 4}) {
    btf.fail_at_view(fail);
    const auto out = dir / "failed.exr";
    CHECK_THROWS_WITH(compress_btf_to_file(btf, o, out),
                      Catch::Contains("simulated read failure at view " + std::to_string(fail)));
    CHECK(!std::filesystem::exists(out));
  }
}

TEST_CASE("pca: a NaN or an infinity in a view is refused naming the lowest light that holds one", "[compress]") {
  SyntheticBtf btf;
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()}) {
    std::vector<Image> images = btf.read_view(1);
    REQUIRE(images.size() > 6);
    images[6].rgb[images[6].rgb.size() / 2] = bad;
    images[4].rgb.back() = bad;  // the last value of the view's last row block
    INFO("bad value " << bad);
    try {
      (void)pca_view(images, cpu_options(3, Storage::Float), "synthetic view 1");
      FAIL("a non-finite value was accepted");
    } catch (const Error& e) {
      const std::string what = e.what();
      CHECK(what.find("synthetic view 1: image of light 4 has a non-finite value") != std::string::npos);
    }
  }
}
