#include <catch2/catch.hpp>

#include <cmath>

#include <opencv2/core.hpp>

#include "bake/render/pile_occlusion.hpp"

TEST_CASE("burial_ao: deeper is darker, and occlusion 0 never darkens", "[render][occlusion]") {
  CHECK(np::render::burial_ao(0.0, 0.0, 0.6) == 1.0);
  CHECK(np::render::burial_ao(-1.0, -1.0, 0.6) == 1.0);  // above the pile top: not buried
  CHECK(np::render::burial_ao(1.0, 0.0, 0.6) == Approx(std::exp(-np::render::kBurialPerD * 0.6)).epsilon(1e-12));
  CHECK(np::render::burial_ao(2.0, 0.0, 0.6) < 0.1);
  CHECK(np::render::burial_ao(0.5, 0.0, 0.6) > 0.7);
  CHECK(np::render::burial_ao(1.0, 1.0, 0.6) < np::render::burial_ao(1.0, 0.0, 0.6));
  CHECK(np::render::burial_ao(3.0, 3.0, 0.0) == 1.0);
}

TEST_CASE("sun_visibility: a step casts a shadow as long as its height over the light's slope", "[render][occlusion]") {
  // 1 mm samples; a 10 mm tall block at columns 40..59 on a 2 mm layer; light from -x at 45
  // degrees, so the block shades the layer on its +x side for 8 mm less the 0.2 mm start offset.
  cv::Mat h(20, 100, CV_32F, cv::Scalar(0.002));
  h(cv::Rect(40, 0, 20, 20)).setTo(0.010);
  cv::Mat vis;
  np::render::sun_visibility(h, {-std::sqrt(0.5), 0.0, std::sqrt(0.5)}, 0.002, 0.001, vis);
  CHECK(vis.at<float>(10, 60) == 0.0f);  // at the foot of the block
  CHECK(vis.at<float>(10, 64) == 0.0f);  // 5 mm out: blocked by 2.8 mm, penumbra 1.8 mm
  // 7 mm out: blocked by 0.8 mm, penumbra 0.4 + 7 x 0.28 mm.
  CHECK(vis.at<float>(10, 66) == Approx(1.0 - 0.8 / (0.4 + 7 * 0.2 / std::sqrt(0.5))).epsilon(1e-4));
  CHECK(vis.at<float>(10, 68) == 1.0f);  // beyond the shadow's end
  CHECK(vis.at<float>(10, 50) == 1.0f);  // the block's top
  CHECK(vis.at<float>(10, 39) == 1.0f);  // the side facing the light
  cv::Mat flat;
  np::render::sun_visibility(h, {0.0, 0.0, 1.0}, 0.002, 0.001, flat);  // light from straight above
  CHECK(cv::countNonZero(flat != 1.0f) == 0);
}
