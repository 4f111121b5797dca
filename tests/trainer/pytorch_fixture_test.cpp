// PairLab's LSTM against PyTorch's nn.LSTMCell on the fixed weights of
// tests/trainer/data/lstm_cell_fixture.json (written by tools/make_lstm_fixture.py).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "trainer/lstm.h"

namespace pairlab::trainer {
namespace {

nlohmann::json fixture() {
  const char* src = std::getenv("PAIRLAB_SOURCE_DIR");
  const std::string path = std::string(src ? src : PAIRLAB_TEST_SOURCE_DIR) +
                           "/tests/trainer/data/lstm_cell_fixture.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return nlohmann::json::parse(in);
}

TEST(PyTorchFixture, LstmForwardAndBackwardMatchTorchLstmCell) {
  const auto j = fixture();
  const int I = j["input"], H = j["hidden"], B = j["batch"], T = j["steps"];
  std::vector<double> buffer(LstmParams<double>::size(I, H)), grad(buffer.size(), 0.0);
  LstmParams<double> p(I, H, buffer.data()), g(I, H, grad.data());
  for (int r = 0; r < 4 * H; ++r) {
    for (int c = 0; c < I; ++c) p.weight(r, c) = j["weight_ih"][r][c];
    for (int c = 0; c < H; ++c) p.weight(r, I + c) = j["weight_hh"][r][c];
    p.bias[r] = j["bias_ih"][r].get<double>() + j["bias_hh"][r].get<double>();
  }
  LstmTape<double> tape;
  tape.resize(I, H, B, T);
  for (int t = 0; t < T; ++t) {
    for (int b = 0; b < B; ++b) {
      for (int k = 0; k < I; ++k) tape.input(t)(k, b) = j["x"][t][b][k];
    }
    tape.forward_step(p, t);
    for (int b = 0; b < B; ++b) {
      for (int k = 0; k < H; ++k) {
        EXPECT_NEAR(tape.hidden(t)(k, b), j["h"][t][b][k].get<double>(), 1e-12) << t << " " << b;
      }
    }
  }
  tape.begin_backward(p);
  Mat<double> dh(H, B);
  for (int t = T - 1; t >= 0; --t) {
    for (int b = 0; b < B; ++b) {
      for (int k = 0; k < H; ++k) dh(k, b) = j["r"][t][b][k];
    }
    tape.backward_step(p, t, dh);
    for (int b = 0; b < B; ++b) {
      for (int k = 0; k < I; ++k) {
        EXPECT_NEAR(tape.d_input()(k, b), j["grad_x"][t][b][k].get<double>(), 1e-12);
      }
    }
  }
  tape.accumulate_gradients(g);
  for (int r = 0; r < 4 * H; ++r) {
    for (int c = 0; c < I; ++c)
      EXPECT_NEAR(g.weight(r, c), j["grad_weight_ih"][r][c].get<double>(), 1e-12);
    for (int c = 0; c < H; ++c)
      EXPECT_NEAR(g.weight(r, I + c), j["grad_weight_hh"][r][c].get<double>(), 1e-12);
    EXPECT_NEAR(g.bias[r], j["grad_bias"][r].get<double>(), 1e-12);
  }
}

}  // namespace
}  // namespace pairlab::trainer
