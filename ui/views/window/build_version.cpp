#include "ui/views/window/build_version.h"

#include "heavelab_build_info.h"

namespace heavelab::ui {

QString buildVersion() {
    return QStringLiteral(HEAVELAB_BUILD_VERSION);
}
QString gitRevision() {
    return QStringLiteral(HEAVELAB_GIT_REVISION);
}

}  // namespace heavelab::ui
