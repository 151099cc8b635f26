# UI tests (QtTest, headless: QT_QPA_PLATFORM=offscreen) and the UI benchmark.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Svg)
