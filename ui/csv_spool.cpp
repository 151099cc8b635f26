#include "ui/csv_spool.h"

#include <QDir>
#include <QFile>
#include <QSaveFile>

#include "model/csv_writer.h"

namespace heavelab::ui {
namespace {
constexpr std::int64_t kFlushBytes = 1 << 18;  // write to disk in 256 KiB pieces
}

CsvSpool::CsvSpool(std::int64_t limitBytes)
    : file_(QDir::tempPath() + QStringLiteral("/heavelab-run-XXXXXX.csv")), limit_(limitBytes) {
    open_ = file_.open();
    if (!open_) error_ = QStringLiteral("cannot create the CSV spool file in %1: %2")
                             .arg(QDir::tempPath(), file_.errorString());
    truncate();
}

std::int64_t CsvSpool::bytes() const {
    return written_ + static_cast<std::int64_t>(buffer_.tellp());
}

void CsvSpool::truncate() {
    buffer_.str(std::string());
    buffer_.clear();
    rows_ = 0;
    written_ = 0;
    full_ = false;
    if (!open_) return;
    file_.resize(0);
    file_.seek(0);
    writeCsvHeader(buffer_);
}

void CsvSpool::write(const Sample& sample) {
    if (!open_ || full_) return;
    writeCsvRow(buffer_, sample);
    ++rows_;
    const auto pending = static_cast<std::int64_t>(buffer_.tellp());
    if (pending >= kFlushBytes) flushBuffer();
    if (written_ + pending >= limit_) {
        flushBuffer();
        full_ = true;
    }
}

void CsvSpool::flushBuffer() {
    if (!open_) return;
    const std::string_view data = buffer_.view();
    if (!data.empty()) {
        const qint64 n = file_.write(data.data(), static_cast<qint64>(data.size()));
        if (n != static_cast<qint64>(data.size())) {
            error_ = QStringLiteral("writing the CSV spool failed: %1").arg(file_.errorString());
            full_ = true;  // stop spooling; the export reports it
        } else {
            written_ += n;
        }
    }
    buffer_.str(std::string());
    buffer_.clear();
}

QString CsvSpool::copyTo(const QString& path) {
    if (!open_) return error_;
    flushBuffer();
    if (!file_.flush()) return QStringLiteral("cannot flush the CSV spool: %1").arg(file_.errorString());

    QFile in(file_.fileName());
    if (!in.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read the CSV spool %1: %2").arg(in.fileName(), in.errorString());
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return QStringLiteral("cannot write %1: %2").arg(path, out.errorString());
    QByteArray chunk;
    std::int64_t left = written_;  // copy exactly the rows of this run
    while (left > 0) {
        chunk = in.read(std::min<std::int64_t>(left, 1 << 20));
        if (chunk.isEmpty()) {
            out.cancelWriting();
            return QStringLiteral("reading the CSV spool failed: %1").arg(in.errorString());
        }
        if (out.write(chunk) != chunk.size()) {
            out.cancelWriting();
            return QStringLiteral("cannot write %1: %2").arg(path, out.errorString());
        }
        left -= chunk.size();
    }
    if (!out.commit()) return QStringLiteral("cannot save %1: %2").arg(path, out.errorString());
    return {};
}

}  // namespace heavelab::ui
