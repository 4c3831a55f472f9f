// Autosave of unsaved edits, and recovery after a crash: a child process autosaves and dies
// without cleaning up, as a crash would leave things; the next window finds and restores it.
#include <sys/wait.h>
#include <unistd.h>

#include <QDir>
#include <QFile>

#include "model/autosave_store.hpp"
#include "model/parameter_diff.hpp"
#include "model/parameter_document.hpp"
#include "rrw/parameter_file.hpp"
#include "ui_test_support.hpp"

using namespace rrw;

namespace {
// Files round-trip values to 1e-12 relative, not bit for bit.
bool sameSet(const ParameterSet& a, const ParameterSet& b) {
  return a.name == b.name && ui::differences(a.values, b.values).empty();
}
}  // namespace

class TestAutosave : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private slots:
  void initTestCase() { test::useTestPaths(); }

  void unsavedEditsAreAutosavedAndCleanedUp() {
    auto w = test::makeWindow(dir_.filePath("live"));
    QVERIFY(w);
    w->autosaveNow();
    QVERIFY(!QFile::exists(w->autosave().path()));  // nothing unsaved, nothing written
    QVERIFY(w->document().setValue(*findParameter("yaw_stiffness"), 123.0));
    w->autosaveNow();  // written on the store's background thread
    w->autosave().flush();
    QVERIFY(QFile::exists(w->autosave().path()));
    // A live session's autosave is not a crash to recover, even seen from another window.
    auto other = test::makeWindow(dir_.filePath("live"));
    QVERIFY(other);
    QVERIFY(other->autosave().orphans().empty());
    // Saving makes the autosave moot.
    QVERIFY(w->saveTo(dir_.filePath("saved.json")));
    QVERIFY(!QFile::exists(w->autosave().path()));
  }

  // Background writes and removals keep the order they were asked in: a discard after a burst
  // of writes leaves no file, and a failing write reports core's message on the GUI thread.
  void backgroundWritesKeepTheirOrder() {
    ui::AutosaveStore store(dir_.filePath("order"));
    QObject context;
    QString error;
    for (int i = 0; i < 20; ++i)
      store.writeInBackground(thesisParameterSet(), QString(), &context,
                              [&](const QString& m) { error = m; });
    store.discard();
    QVERIFY(!QFile::exists(store.path()));
    QVERIFY(error.isEmpty());

    ui::AutosaveStore gone(dir_.filePath("gone"));
    QVERIFY(QDir(dir_.filePath("gone")).removeRecursively());
    gone.writeInBackground(thesisParameterSet(), QString(), &context,
                           [&](const QString& m) { error = m; });
    gone.flush();
    QTRY_VERIFY(!error.isEmpty());
    QVERIFY2(error.contains(QStringLiteral("gone")), qPrintable(error));
  }

  void crashedSessionIsRecovered() {
    const QString crashDir = dir_.filePath("crash");
    const QString origin = dir_.filePath("origin.json");
    saveParameterFile(origin.toStdString(), thesisParameterSet(), UnitSystem::Imperial);
    ParameterSet edited = thesisParameterSet();
    edited.values.warp_stiffness = 600.0;
    edited.values.creep_factor = 0.55;

    const pid_t child = fork();
    QVERIFY(child >= 0);
    if (child == 0) {
      // The crashing session: autosave, then die without destructors.
      ui::AutosaveStore store(crashDir);
      store.write(edited, origin);
      _exit(0);
    }
    int status = 0;
    QCOMPARE(waitpid(child, &status, 0), child);

    auto w = test::makeWindow(crashDir);
    QVERIFY(w);
    const auto orphans = w->autosave().orphans();
    QCOMPARE(orphans.size(), std::size_t{1});
    QCOMPARE(orphans[0].originPath, origin);
    QVERIFY(sameSet(orphans[0].set, edited));

    w->recover(orphans[0]);
    QVERIFY(sameSet(w->document().set(), edited));
    QCOMPARE(w->document().filePath(), origin);
    QVERIFY(w->document().isModified());  // recovered, not yet saved
    QVERIFY(!QFile::exists(orphans[0].autosavePath));
    w->autosave().flush();  // the recovered edits are written on the background thread
    QVERIFY(QFile::exists(w->autosave().path()));  // now this session's unsaved edits
    QVERIFY(w->autosave().orphans().empty());
    // Undo goes back to the file as it is on disk.
    w->document().undoStack()->undo();
    QVERIFY(sameSet(w->document().set(), thesisParameterSet()));
  }
};

QTEST_MAIN(TestAutosave)
#include "test_autosave.moc"
