// Frames from a run's process are untrusted bytes: their bounds are checked on the header,
// before anything is allocated for them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "bench_mpi/records.hpp"
#include "bench_mpi/wire.hpp"

namespace bench_mpi {
namespace {

std::string header(std::int64_t kind, std::uint64_t size) {
    std::string bytes(reinterpret_cast<const char*>(&kind), sizeof kind);
    bytes.append(reinterpret_cast<const char*>(&size), sizeof size);
    return bytes;
}

std::vector<Frame> readAll(FrameReader& reader, const std::string& bytes) {
    return reader.append(bytes.data(), bytes.size());
}

TEST(Frames, ReadFrameRefusesAHeaderOverTheLimitBeforeReadingItsPayload) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const std::string bytes = header(3, std::uint64_t{1} << 63);
    ASSERT_EQ(write(fds[1], bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    EXPECT_THROW(readFrame(fds[0], kResultFrameLimit), FrameError);
    close(fds[0]);
    close(fds[1]);
}

TEST(Frames, ReadFrameReadsAFrameAtTheLimit) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    writeFrame(fds[1], 2, "four");
    const auto frame = readFrame(fds[0], 4);
    ASSERT_TRUE(frame);
    EXPECT_EQ(frame->kind, 2);
    EXPECT_EQ(frame->payload, "four");
    close(fds[1]);
    EXPECT_FALSE(readFrame(fds[0], 4));  // a clean end
    close(fds[0]);
}

TEST(Frames, TheReaderRefusesSizesThatWouldWrapAndKindsThatAreNoInt) {
    for (const std::string& bad : {header(3, ~std::uint64_t{0}), header(3, kResultFrameLimit + 1),
                                   header(std::int64_t{1} << 32 | 3, 0)}) {
        FrameReader reader(kResultFrameLimit);
        EXPECT_THROW(readAll(reader, bad), FrameError);
    }
}

TEST(Frames, TheReaderTakesFramesByteByByteAndSeveralAtOnce) {
    const std::string two = header(1, 3) + "abc" + header(2, 0) + header(3, 1) + "z";
    FrameReader bytewise(16);
    std::vector<Frame> frames;
    for (const char byte : two)
        for (Frame& frame : bytewise.append(&byte, 1)) frames.push_back(std::move(frame));
    FrameReader atOnce(16);
    std::vector<Frame> together = readAll(atOnce, two);
    for (const auto* got : {&frames, &together}) {
        ASSERT_EQ(got->size(), 3u);
        EXPECT_EQ((*got)[0].kind, 1);
        EXPECT_EQ((*got)[0].payload, "abc");
        EXPECT_EQ((*got)[1].kind, 2);
        EXPECT_EQ((*got)[1].payload, "");
        EXPECT_EQ((*got)[2].payload, "z");
    }
}

TEST(Frames, GarbageDoesNotDecodeIntoARecord) {
    EXPECT_THROW(decode<RunRecord>(std::string(64, '\x5a')), std::runtime_error);
    EXPECT_THROW(decode<RunRecord>(std::string(3, '\xff')), std::runtime_error);
}

}  // namespace
}  // namespace bench_mpi
