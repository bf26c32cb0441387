#include "gait_store.h"

#include "gait/gait_file.h"
#include "link/crc32.h"
#include "link/transport/link_text.h"

#include <cstdio>
#include <exception>

namespace gs::robotd {

using link::UploadAck;
using link::UploadStatus;

namespace {
std::string hex32(uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", v);
    return text;
}
} // namespace

GaitStore::GaitStore(Config config, Log log)
    : config_(std::move(config)), log_(std::move(log)),
      slots_(static_cast<size_t>(config_.gaitSlots)) {}

UploadAck GaitStore::ack(uint16_t index, UploadStatus status) const {
    UploadAck a;
    a.slot = staging_ ? staging_->slot : lastSlot_;
    a.chunkIndex = index;
    a.status = status;
    a.bytesReceived = staging_ ? static_cast<uint32_t>(staging_->data.size()) : 0;
    return a;
}

UploadAck GaitStore::fail(uint16_t index, UploadStatus status, const std::string& why) {
    UploadAck a = ack(index, status);
    if (staging_)
        log_("upload into slot " + std::to_string(staging_->slot) +
             " failed: " + link::uploadStatusText(status) + (why.empty() ? "" : ": " + why) +
             "; staging discarded, the slot keeps its previous gait");
    staging_.reset();
    return a;
}

UploadAck GaitStore::begin(const link::UploadBegin& m, int playingSlot, int64_t now_ms) {
    lastCommit_.reset();
    lastSlot_ = m.slot;
    if (staging_) {
        log_("UPLOAD_BEGIN during an upload: starting over");
        staging_.reset();
    }
    if (m.slot >= config_.gaitSlots)
        return ack(link::kAckIndexBegin, UploadStatus::BadSlot);
    const uint64_t capacity = uint64_t(m.chunkCount) * config_.maxChunkSize;
    if (m.totalSize == 0 || m.totalSize > config_.maxGaitSize || m.chunkCount == 0 ||
        m.chunkCount > link::kMaxChunkCount || capacity < m.totalSize || m.chunkCount > m.totalSize)
        return ack(link::kAckIndexBegin, UploadStatus::TooLarge);
    if (m.slot == playingSlot)
        return ack(link::kAckIndexBegin, UploadStatus::Busy);
    Staging s;
    s.slot = m.slot;
    s.totalSize = m.totalSize;
    s.chunkCount = m.chunkCount;
    s.crc = m.gaitCrc32;
    s.data.reserve(m.totalSize);
    s.lastFrame_ms = now_ms;
    staging_ = std::move(s);
    return ack(link::kAckIndexBegin, UploadStatus::Ok);
}

UploadAck GaitStore::chunk(const link::UploadChunk& m, int64_t now_ms) {
    lastCommit_.reset();
    if (!staging_)
        return ack(m.index, UploadStatus::NotStarted);
    Staging& s = *staging_;
    s.lastFrame_ms = now_ms;
    if (s.expected > 0 && m.index == s.expected - 1)
        return ack(m.index, UploadStatus::Ok); // its ACK was lost: nothing appended
    if (m.index >= s.chunkCount)
        return fail(m.index, UploadStatus::Overflow, "chunk index beyond the announced count");
    if (m.index != s.expected)
        return ack(m.index, UploadStatus::BadChunkIndex);
    if (m.data.empty() || m.data.size() > config_.maxChunkSize)
        return ack(m.index, UploadStatus::BadChunkSize);
    if (s.data.size() + m.data.size() > s.totalSize)
        return fail(m.index, UploadStatus::Overflow, "more data than announced");
    s.data.insert(s.data.end(), m.data.begin(), m.data.end());
    ++s.expected;
    return ack(m.index, UploadStatus::Ok);
}

UploadAck GaitStore::end(const link::UploadEnd& m) {
    if (!staging_) {
        if (lastCommit_ && lastCommit_->slot == m.slot && lastCommit_->totalSize == m.totalSize &&
            lastCommit_->crc == m.gaitCrc32) {
            UploadAck a = ack(link::kAckIndexEnd, UploadStatus::Ok);
            a.slot = m.slot;
            a.bytesReceived = m.totalSize;
            return a; // the commit's ACK was lost and END came again
        }
        return ack(link::kAckIndexEnd, UploadStatus::NotStarted);
    }
    Staging& s = *staging_;
    if (s.expected != s.chunkCount || s.data.size() != s.totalSize)
        return fail(link::kAckIndexEnd, UploadStatus::Incomplete,
                    std::to_string(s.expected) + " of " + std::to_string(s.chunkCount) +
                        " chunks, " + std::to_string(s.data.size()) + " of " +
                        std::to_string(s.totalSize) + " bytes");
    if (m.slot != s.slot || m.totalSize != s.totalSize || m.gaitCrc32 != s.crc)
        return fail(link::kAckIndexEnd, UploadStatus::SizeMismatch, "");
    const uint32_t crc = link::crc32(s.data.data(), s.data.size());
    if (crc != s.crc)
        return fail(link::kAckIndexEnd, UploadStatus::ChecksumMismatch,
                    "received " + hex32(crc) + ", announced " + hex32(s.crc));
    StoredGait stored;
    try {
        const std::string text(s.data.begin(), s.data.end());
        stored.gait =
            gait::parseGait(text, "upload into slot " + std::to_string(s.slot), config_.ranges);
    } catch (const std::exception& e) {
        return fail(link::kAckIndexEnd, UploadStatus::InvalidGait, e.what());
    }
    stored.bytes = std::move(s.data);
    stored.crc32 = crc;
    const uint8_t slot = s.slot;
    const uint32_t size = s.totalSize;
    log_("slot " + std::to_string(slot) + ": committed " + std::to_string(size) +
         " bytes, CRC-32 " + hex32(crc) + ", gait \"" + stored.gait.name + "\"");
    slots_[slot] = std::move(stored); // the commit: one assignment
    UploadAck a = ack(link::kAckIndexEnd, UploadStatus::Ok);
    a.bytesReceived = size;
    staging_.reset();
    lastCommit_ = Commit{slot, size, crc};
    return a;
}

UploadAck GaitStore::abort(const link::UploadAbort& m) {
    lastCommit_.reset();
    if (staging_)
        log_("upload into slot " + std::to_string(staging_->slot) +
             " aborted by the host; the slot keeps its previous gait");
    staging_.reset();
    lastSlot_ = m.slot;
    return ack(link::kAckIndexAbort, UploadStatus::Aborted);
}

bool GaitStore::discard(const std::string& why) {
    if (!staging_)
        return false;
    log_("upload into slot " + std::to_string(staging_->slot) + " discarded (" + why +
         "); the slot keeps its previous gait");
    staging_.reset();
    return true;
}

void GaitStore::tick(int64_t now_ms) {
    if (staging_ && now_ms - staging_->lastFrame_ms > config_.silenceTimeout_ms)
        discard("no UPLOAD_* frame for " + std::to_string(config_.silenceTimeout_ms / 1000) + " s");
}

uint16_t GaitStore::validMask() const {
    uint16_t mask = 0;
    for (size_t i = 0; i < slots_.size() && i < 16; ++i)
        if (slots_[i])
            mask = static_cast<uint16_t>(mask | (1u << i));
    return mask;
}

const StoredGait* GaitStore::slot(int index) const {
    if (index < 0 || index >= static_cast<int>(slots_.size()) || !slots_[index])
        return nullptr;
    return &*slots_[index];
}

} // namespace gs::robotd
