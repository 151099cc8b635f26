# Precompiled headers for the heavy Qt headers, which otherwise are parsed again in every
# translation unit: Qt Core for ui/session, Qt Widgets for ui/views and the UI tests. Only
# headers every target of a kind includes anyway: Qt Charts stays out (it belongs to
# ui/views/charts/ alone), and so does anything of our own. nlohmann/json and CLI11 are not
# precompiled: measured, the CLI's files then took as long or longer (their time goes into
# template instantiation, and GCC instantiates what a precompiled header holds in every file).
# HEAVELAB_PCH=OFF builds without them, to check that every file includes what it uses.
option(HEAVELAB_PCH "Precompile the heavy Qt headers" ON)

set(_heavelab_pch_qt_core <QtCore/QObject> <QtCore/QString> <QtCore/QStringList> <QtCore/QFile>
    <QtCore/QDir> <QtCore/QFileInfo> <QtCore/QTimer> <QtCore/QElapsedTimer> <QtCore/QMetaType>)
set(_heavelab_pch_qt_widgets ${_heavelab_pch_qt_core} <QtGui/QPainter> <QtGui/QColor>
    <QtWidgets/QWidget> <QtWidgets/QMainWindow> <QtWidgets/QLabel> <QtWidgets/QComboBox>
    <QtWidgets/QPushButton> <QtWidgets/QSpinBox> <QtWidgets/QDoubleSpinBox>
    <QtWidgets/QBoxLayout> <QtWidgets/QFormLayout> <QtWidgets/QTableWidget>
    <QtWidgets/QHeaderView> <QtWidgets/QMenu>)
set(_heavelab_pch_qt_test ${_heavelab_pch_qt_widgets} <QtTest/QTest> <QtTest/QSignalSpy>
    <QtCore/QTemporaryDir> <QtCore/QProcess>)

# heavelab_precompile_headers(<target> qt_core|qt_widgets|qt_test)
function(heavelab_precompile_headers target kind)
  if(HEAVELAB_PCH)
    target_precompile_headers(${target} PRIVATE ${_heavelab_pch_${kind}})
  endif()
endfunction()

# heavelab_reuse_precompiled_headers(<target> <from>): <from>'s headers, compiled once for both
# (the two must be compiled with the same flags)
function(heavelab_reuse_precompiled_headers target from)
  if(HEAVELAB_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
