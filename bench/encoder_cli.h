#pragma once
// The encoder options of every bench subcommand that takes --encoder: add them with addTo(), build
// the encoder with make().

#include "encoder/encoder.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

namespace mb::bench {

/// --encoder SPEC, --precision fp32|bf16, --batch N, --threads N, --input-size N, --backend.
struct EncoderCli {
  std::string spec;
  std::string precision = "fp32";
  std::string backend = "auto";
  int batch = 16;
  int threads = 0;
  int input_size = 0;

  /// Adds the options to `command`; --encoder is required when `required`.
  void addTo(CLI::App& command, bool required = true) {
    auto* e = command.add_option("--encoder", spec, "encoder spec:\n" + encoderSpecHelp());
    if (required) e->required();
    command.add_option("--precision", precision, "fp32 (reference) or bf16 (fast on CPUs with AVX512-BF16)")
        ->check(CLI::IsMember({"fp32", "bf16"}))
        ->capture_default_str();
    command.add_option("--batch", batch, "images per forward pass")->check(CLI::Range(1, 4096))->capture_default_str();
    command.add_option("--threads", threads, "CPU threads (0: all)")->check(CLI::Range(0, 1024))->capture_default_str();
    command.add_option("--input-size", input_size, "network input side in pixels (0: the encoder's, e.g. 224)")
        ->check(CLI::Range(0, 4096))
        ->capture_default_str();
    command.add_option("--backend", backend, "auto, onednn or libtorch")
        ->check(CLI::IsMember({"auto", "onednn", "libtorch"}))
        ->capture_default_str();
  }

  /// The EncoderOptions these flags describe.
  EncoderOptions options() const {
    EncoderOptions o;
    o.precision = parsePrecision(precision);
    o.backend = parseBackend(backend);
    o.batch_size = batch;
    o.threads = threads;
    o.input_size = input_size;
    return o;
  }

  /// Builds the encoder (throws std::runtime_error naming the spec or file on errors).
  std::unique_ptr<Encoder> make() const { return makeEncoder(spec, options()); }
};

}  // namespace mb::bench
