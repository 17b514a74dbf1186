#include "mainwindowtest.h"

#include "document/document.h"
#include "mainwindow.h"

#include "workbenchhelpers.h"
#include <QUndoStack>
#include <QtTest>

namespace skytrace::test {

MainWindowTest::MainWindowTest()
    : MainWindowTest(Setup {})
{ }

MainWindowTest::MainWindowTest(Setup setup)
    : m_setup(setup)
{ }

MainWindowTest::~MainWindowTest() = default;

void MainWindowTest::initTestCase() { QVERIFY2(setUpMainWindowTests(), "the demo experiment is missing"); }

void MainWindowTest::init()
{
    m_window = std::make_unique<MainWindow>();
    if (m_setup.desktopSize)
        m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    if (m_setup.desktopSize) {
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    }
    m_document = m_window->document();
    m_document->setSyncBudgetMs(1e9); // deterministic: every rerun on this thread
    if (m_setup.openDemo)
        openDemo();
}

void MainWindowTest::cleanup()
{
    if (m_document)
        m_document->undoStack()->setClean();
    m_window.reset();
    m_document = nullptr;
}

void MainWindowTest::openDemo()
{
    QVERIFY2(m_window->openProject(demoProject(), true), qPrintable(m_window->lastError()));
    QCoreApplication::processEvents();
}

} // namespace skytrace::test
