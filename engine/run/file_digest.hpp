#pragma once
// SHA-256 digests of output files (OpenSSL's EVP interface, Debian's libssl): the synth
// experiment records each EDF recording's digest in metrics.json, and `bcisim regress` keeps the
// digest of every file of a baseline run (files.sha256, in `sha256sum` format), so that a change
// of any byte shows and anyone can check a file with coreutils' sha256sum.
#include <filesystem>
#include <string>
#include <string_view>

namespace bcisim::run {

// Lower-case hex digest of the bytes.
std::string sha256_hex(std::string_view bytes);
// Lower-case hex digest of a file's contents. Throws std::runtime_error if it cannot be read.
std::string sha256_hex_of_file(const std::filesystem::path& file);

}  // namespace bcisim::run
