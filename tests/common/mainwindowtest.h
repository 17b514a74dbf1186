#pragma once

// The base of the QtTest classes that drive the real main window (tests/app), after LabPlot's
// tests/CommonTest.h: the set-up every one of them needs lives here once. A test class derives from
// MainWindowTest, says in its constructor how each test's window starts (Setup), and writes only its
// test functions:
//
//   initTestCase()  isolates the run (setUpMainWindowTests(): QStandardPaths' test mode, this
//                   executable's own settings and autosave folder, no modal dialogs); fails if the
//                   demo experiment is missing.
//   init()          a new MainWindow per test, shown (and, at the desktop size, active), its document
//                   rerunning synchronously, with the demo open if Setup::openDemo.
//   cleanup()       marks the document clean (no autosave copy, no "save changes?") and destroys the
//                   window, so that no test sees the state of the one before.
//
// The three are protected slots: QtTest finds them by name in the derived class's meta-object, and
// only private slots count as test functions. A class that needs more per test declares its own
// init() / cleanup() slot and calls MainWindowTest::init() / cleanup() from it. The window is owned
// here; m_document is the window's and lives as long as it.

#include <QObject>

#include <memory>

namespace skytrace {
class Document;
class MainWindow;
} // namespace skytrace

namespace skytrace::test {

class MainWindowTest : public QObject
{
    Q_OBJECT

public:
    // How init() starts each test's window.
    struct Setup
    {
        // 1600×1000 and the active window (shortcuts and focus work, whatever the offscreen screen
        // is); false: Qt's own size, exposed but not activated.
        bool desktopSize = true;
        // The demo opened before each test; false: the empty window, and tests call openDemo().
        bool openDemo = false;
    };

    MainWindowTest(); // the default Setup
    explicit MainWindowTest(Setup setup);
    ~MainWindowTest() override;

protected slots:
    void initTestCase();
    void init();
    void cleanup();

protected:
    // Opens the demo project quietly (a failure is the test's, with the window's message) and lets
    // the views take it up.
    void openDemo();

    std::unique_ptr<MainWindow> m_window;
    Document *m_document = nullptr;

private:
    const Setup m_setup;
};

} // namespace skytrace::test
