// libFuzzer target on the deck reader: lexer (io/deck.cpp), parameters and expressions, keyword
// handlers and the compile step (io/keywords.cpp, io/resolve.cpp). Any input must compile or
// throw InputError; anything else (another exception, a crash, a hang, a sanitizer report) is a
// bug. Build and run: scripts/fuzz.sh [seconds] (clang, -fsanitize=fuzzer,address,undefined;
// seed corpus: tests/regression/*/deck.k, examples/*.k). A crashing input becomes a regression
// test in tests/unit/io/reader_fuzz_test.cpp.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "io/compile.hpp"
#include "io/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Inputs past 256 kB only slow the search down; the reader is linear in the input.
    if (size > 256 * 1024) return 0;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    // *INCLUDE of a device or a kernel file reads without end: a property of the file, not of
    // the reader (includes are resolved relative to a folder that holds no decks).
    for (const char* dev : {"/dev/", "/proc/", "/sys/"})
        if (text.find(dev) != std::string_view::npos) return 0;
    try {
        const myodyn::io::Deck deck =
            myodyn::io::read_deck_from_string(std::string(text), "/nonexistent-fuzz-dir/fuzz.k");
        const myodyn::io::CompileResult r = myodyn::io::compile_deck(deck);
        (void)r;
    } catch (const myodyn::InputError&) {
        // A located message for a bad deck: the expected outcome.
    }
    return 0;
}
