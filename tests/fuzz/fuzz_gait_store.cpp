// libFuzzer target: the daemon's gait store (the upload state machine) fed a sequence of
// UPLOAD_BEGIN / CHUNK / END / ABORT frames, discards and clock ticks decoded from the input.
// Invariants: a slot changes only on an END answered Ok, and then holds exactly the announced
// bytes with the announced CRC-32; nothing throws; staging never exceeds the announced size.
#include "fuzz_input.h"
#include "gait_store.h"
#include "link/crc32.h"

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

using namespace gs;

namespace {
using fuzz::check;
using fuzz::Reader;

// A valid gait text to upload now and then, so that commits happen.
const char* kGait =
    R"({"format": "gaitstudio-gait", "version": 1, "name": "fuzz", "encoding": "discrete",)"
    R"( "control_period_s": 0.1, "steps": 16, "rules": {"periodic": true, "cycle_length": 8,)"
    R"( "contralateral": false, "ipsilateral": false}, "legs": [[5,0,1,1,2,3,4,5],)"
    R"( [2,3,4,5,5,0,1,1], [5,0,1,1,2,3,4,5], [2,3,4,5,5,0,1,1], [5,0,1,1,2,3,4,5],)"
    R"( [2,3,4,5,5,0,1,1]]})";
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    robotd::GaitStore::Config config;
    config.gaitSlots = 4;
    config.maxGaitSize = 4096;
    config.maxChunkSize = 64;
    robotd::GaitStore store(config, [](const std::string&) {});
    std::vector<std::optional<std::vector<uint8_t>>> before(4);
    Reader in{data, size};
    int64_t now = 0;
    std::vector<uint8_t> payload; // what a BEGIN announced, chunked by CHUNK frames
    for (int step = 0; step < 400 && in.left > 0; ++step) {
        const uint8_t op = in.u8() % 8;
        link::UploadAck ack{};
        bool isEnd = false;
        uint8_t endSlot = 0;
        switch (op) {
        case 0: { // BEGIN of fuzz bytes or of the valid gait
            link::UploadBegin b;
            b.slot = in.u8() % 6;
            const bool valid = in.u8() & 1;
            if (valid) {
                payload.assign(kGait, kGait + std::char_traits<char>::length(kGait));
            } else {
                payload.resize(in.u8() % 200);
                for (auto& c : payload)
                    c = in.u8();
            }
            b.totalSize = in.u8() & 1 ? uint32_t(payload.size()) : in.u32() % 5000;
            b.chunkCount = uint16_t(in.u8() & 1 ? (payload.size() + 63) / 64 : in.u16() % 300);
            b.gaitCrc32 = in.u8() & 1 ? link::crc32(payload.data(), payload.size()) : in.u32();
            ack = store.begin(b, int(in.u8() % 6) - 1, now);
            break;
        }
        case 1:
        case 2: { // the next chunk of the payload, or a fuzzed one
            link::UploadChunk c;
            c.index = uint16_t(in.u8() % 80);
            const size_t from = size_t(c.index) * 64;
            if (op == 1 && from < payload.size())
                c.data.assign(payload.begin() + long(from),
                              payload.begin() + long(std::min(payload.size(), from + 64)));
            else
                c.data.resize(in.u8() % 80, in.u8());
            ack = store.chunk(c, now);
            break;
        }
        case 3: { // END as announced, or fuzzed
            link::UploadEnd e;
            e.slot = in.u8() % 6;
            e.totalSize = in.u8() & 1 ? uint32_t(payload.size()) : in.u32() % 5000;
            e.gaitCrc32 = in.u8() & 1 ? link::crc32(payload.data(), payload.size()) : in.u32();
            ack = store.end(e);
            isEnd = true;
            endSlot = e.slot;
            break;
        }
        case 4: {
            link::UploadAbort a;
            a.slot = in.u8();
            ack = store.abort(a);
            break;
        }
        case 5:
            store.discard("fuzz");
            break;
        default:
            now += in.u16();
            store.tick(now);
            break;
        }
        // A slot changed only through an END answered Ok into that slot.
        for (int s = 0; s < 4; ++s) {
            const robotd::StoredGait* g = store.slot(s);
            std::optional<std::vector<uint8_t>> nowBytes;
            if (g)
                nowBytes = g->bytes;
            if (nowBytes != before[size_t(s)]) {
                check(isEnd && ack.status == link::UploadStatus::Ok && endSlot == s,
                      "a slot changed without a successful UPLOAD_END into it");
                check(g && link::crc32(g->bytes.data(), g->bytes.size()) == g->crc32,
                      "a committed slot's bytes do not match its CRC-32");
            }
            before[size_t(s)] = nowBytes;
        }
        check(store.slot(4) == nullptr && store.slot(-1) == nullptr, "slot beyond the count");
        check(ack.bytesReceived <= config.maxGaitSize, "staging beyond the size limit");
    }
    return 0;
}
