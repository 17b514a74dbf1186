#pragma once

// SegmentActions: the Segments menu's edits of the selected segment, for the keyboard (issue #28:
// split, merge and set-model were only in the timeline's context menu). Split splits at the
// selected point (the dashed line) or, with none inside the segment, in its middle, through the
// timeline's splitAt() (its checks, message and selection); Merge with Next and Set Model push the
// commands the timeline's menu pushes (MergeSegmentsCommand, EditSegmentCommand). Disabled without
// a selected segment. A child of the window; its actions carry the window-wide shortcuts.

#include <QObject>

#include <vector>

class QAction;
class QActionGroup;
class QMenu;
class QWidget;

namespace skytrace {

class Document;
class TimelineView;

class SegmentActions : public QObject
{
    Q_OBJECT

public:
    SegmentActions(Document *document, TimelineView *timeline, QWidget *window);

    QAction *split() const { return m_split; } // Ctrl+I
    QAction *merge() const { return m_merge; } // Ctrl+J
    // One per segmentModelChoices() entry, in its order: Ctrl+1, Ctrl+2, … for the models, Ctrl+0
    // for Exclude; the selected segment's is checked.
    const std::vector<QAction *> &models() const { return m_models; }
    // Adds the actions (the models as a "Set Model" submenu) to a menu.
    void addTo(QMenu *menu) const;

signals:
    void message(const QString &text); // for the status bar

private:
    void update();
    void splitSelected();
    void mergeSelected();
    void setModel(int model);

    Document *m_document;
    TimelineView *m_timeline;
    QAction *m_split;
    QAction *m_merge;
    QActionGroup *m_modelGroup;
    std::vector<QAction *> m_models;
};

} // namespace skytrace
