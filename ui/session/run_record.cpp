#include "ui/session/run_record.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <QDir>
#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace heavelab::ui {
namespace {

constexpr std::size_t kSegmentBytes = static_cast<std::size_t>(kSegmentRows * kRowBytes);
constexpr std::size_t kFlushFloats = 4096 * kRowFloats;  // ~295 kB: flush in big pieces

QString errnoText() { return QString::fromLocal8Bit(std::strerror(errno)); }

}  // namespace

QString recordSegmentPath(const QString& dir, std::uint64_t runId, long segment) {
    return QStringLiteral("%1/run%2-%3.f32").arg(dir).arg(runId).arg(segment, 5, 10, QLatin1Char('0'));
}

// ---- writer (worker thread)

RecordWriter::RecordWriter(QString dir, std::int64_t capBytes)
    : dir_(std::move(dir)),
      capSegments_(std::max<long>(2, static_cast<long>(capBytes / static_cast<std::int64_t>(kSegmentBytes)))) {
    buffer_.reserve(kFlushFloats + kRowFloats);
}

RecordWriter::~RecordWriter() { removeRun(); }

void RecordWriter::removeRun() {
    closeSegment();
    if (runId_ == 0) return;
    const long last = rows_ / kSegmentRows;
    for (long s = firstRow_ / kSegmentRows; s <= last; ++s)
        QFile::remove(recordSegmentPath(dir_, runId_, s));
}

void RecordWriter::begin(std::uint64_t runId) {
    removeRun();
    runId_ = runId;
    rows_ = firstRow_ = 0;
    buffer_.clear();
    error_.clear();
}

void RecordWriter::restart(std::uint64_t runId, long keepRows) {
    flush();
    closeSegment();
    keepRows = std::clamp(keepRows, firstRow_, rows_);
    std::vector<float> kept(static_cast<std::size_t>((keepRows - firstRow_) * static_cast<long>(kRowFloats)));
    const long first = firstRow_;
    bool ok = !failed();
    for (long k = first; ok && k < keepRows;) {
        const long seg = k / kSegmentRows;
        const long n = std::min(keepRows, (seg + 1) * kSegmentRows) - k;
        QFile f(recordSegmentPath(dir_, runId_, seg));
        ok = f.open(QIODevice::ReadOnly) && f.seek((k - seg * kSegmentRows) * kRowBytes);
        const auto bytes = n * kRowBytes;
        ok = ok && f.read(reinterpret_cast<char*>(kept.data() + (k - first) * static_cast<long>(kRowFloats)), bytes) == bytes;
        k += n;
    }
    begin(runId);
    if (!ok) {
        error_ = QStringLiteral("cannot copy the run record for the backtrack");
        return;
    }
    rows_ = firstRow_ = first;  // segment-aligned: the copy starts a segment like the original
    buffer_ = std::move(kept);
    flush();
    buffer_.reserve(kFlushFloats + kRowFloats);
}

void RecordWriter::append(const Sample& s) {
    if (failed()) return;
    for (const SignalSpec& spec : signalTable()) buffer_.push_back(static_cast<float>(spec.read(s)));
    if (buffer_.size() >= kFlushFloats) flush();
}

void RecordWriter::appendRow(const double* values) {
    if (failed()) return;
    for (std::size_t i = 0; i < kRowFloats; ++i) buffer_.push_back(static_cast<float>(values[i]));
    if (buffer_.size() >= kFlushFloats) flush();
}

bool RecordWriter::openSegment(long seg) {
    closeSegment();
    const QByteArray path = QFile::encodeName(recordSegmentPath(dir_, runId_, seg));
    fd_ = ::open(path.constData(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    // full size up front (sparse): a reader can map the whole segment without SIGBUS
    if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(kSegmentBytes)) != 0) {
        error_ = QStringLiteral("cannot write the run record %1: %2")
                     .arg(QString::fromLocal8Bit(path), errnoText());
        closeSegment();
        return false;
    }
    openSeg_ = seg;
    return true;
}

void RecordWriter::closeSegment() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    openSeg_ = -1;
}

bool RecordWriter::flush() {
    if (failed()) return false;
    std::size_t done = 0;  // floats of buffer_ written
    while (done < buffer_.size()) {
        const long seg = rows_ / kSegmentRows;
        if (seg != openSeg_ && !openSegment(seg)) break;
        const long inSeg = rows_ - seg * kSegmentRows;
        const long n = std::min<long>(kSegmentRows - inSeg,
                                      static_cast<long>((buffer_.size() - done) / kRowFloats));
        const auto bytes = static_cast<std::size_t>(n * kRowBytes);
        const char* src = reinterpret_cast<const char*>(buffer_.data() + done);
        std::size_t put = 0;
        while (put < bytes) {
            const ssize_t w = ::pwrite(fd_, src + put, bytes - put,
                                       static_cast<off_t>(inSeg * kRowBytes + static_cast<long>(put)));
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) {
                error_ = QStringLiteral("writing the run record failed: %1").arg(errnoText());
                break;
            }
            put += static_cast<std::size_t>(w);
        }
        if (failed()) break;
        rows_ += n;
        done += static_cast<std::size_t>(n) * kRowFloats;
        // over the cap: the oldest segment goes (the charts lose the oldest history only)
        while (rows_ / kSegmentRows - firstRow_ / kSegmentRows + 1 > capSegments_) {
            QFile::remove(recordSegmentPath(dir_, runId_, firstRow_ / kSegmentRows));
            firstRow_ = (firstRow_ / kSegmentRows + 1) * kSegmentRows;
        }
    }
    buffer_.clear();
    if (failed()) closeSegment();
    return !failed();
}

std::int64_t RecordWriter::bytesOnDisk() const {
    return static_cast<std::int64_t>(rows_ - firstRow_) * kRowBytes;
}

// ---- reader (UI thread)

RecordReader::~RecordReader() { close(); }

void RecordReader::open(const QString& dir, std::uint64_t runId) {
    close();
    dir_ = dir;
    runId_ = runId;
}

void RecordReader::close() {
    for (void*& m : maps_)
        if (m != nullptr) ::munmap(m, kSegmentBytes);
    maps_.clear();
    used_.clear();
    mapped_ = 0;
    firstRow_ = rows_ = 0;
}

void RecordReader::setExtent(long firstRow, long rows) {
    firstRow_ = firstRow;
    rows_ = rows;
    unmapBelow(firstRow / kSegmentRows);
}

void RecordReader::unmapBelow(long seg) {
    for (long s = 0; s < std::min<long>(seg, static_cast<long>(maps_.size())); ++s) {
        void*& m = maps_[static_cast<std::size_t>(s)];
        if (m != nullptr) {
            ::munmap(m, kSegmentBytes);
            --mapped_;
        }
        m = nullptr;
    }
}

void RecordReader::unmapLeastRecent() const {
    std::size_t victim = maps_.size();
    for (std::size_t s = 0; s < maps_.size(); ++s)
        if (maps_[s] != nullptr && (victim == maps_.size() || used_[s] < used_[victim])) victim = s;
    if (victim == maps_.size()) return;
    ::munmap(maps_[victim], kSegmentBytes);
    maps_[victim] = nullptr;
    --mapped_;
}

const float* RecordReader::mapSegment(long seg) const {
    if (static_cast<std::size_t>(seg) >= maps_.size()) {
        maps_.resize(static_cast<std::size_t>(seg) + 1, nullptr);
        used_.resize(maps_.size(), 0);
    }
    used_[static_cast<std::size_t>(seg)] = ++clock_;
    if (maps_[static_cast<std::size_t>(seg)] == nullptr && mapped_ >= kMaxMappedSegments) unmapLeastRecent();
    void*& m = maps_[static_cast<std::size_t>(seg)];
    if (m == nullptr) {
        const QByteArray path = QFile::encodeName(recordSegmentPath(dir_, runId_, seg));
        const int fd = ::open(path.constData(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) return nullptr;
        void* p = ::mmap(nullptr, kSegmentBytes, PROT_READ, MAP_SHARED, fd, 0);
        ::close(fd);  // the mapping keeps the file
        if (p == MAP_FAILED) return nullptr;
        m = p;
        ++mapped_;
    }
    return static_cast<const float*>(m);
}

const float* RecordReader::row(long k) const {
    if (k < firstRow_ || k >= rows_ || runId_ == 0) return nullptr;
    const long seg = k / kSegmentRows;
    const float* base = mapSegment(seg);
    return base == nullptr ? nullptr : base + static_cast<std::size_t>(k - seg * kSegmentRows) * kRowFloats;
}

}  // namespace heavelab::ui
