#include "engine_menu.h"
#include "project_document.h"
#include "sim/engine.h"

#include <QActionGroup>

namespace gs::studio {

QMenu* makeEngineMenu(ProjectDocument* document, QWidget* parent) {
    auto* menu = new QMenu(QObject::tr("Physics &engine"), parent);
    auto* group = new QActionGroup(menu);
    const std::pair<sim::Engine, QString> engines[] = {
        {sim::Engine::Ode, QObject::tr("&ODE (the paper's, exact)")},
        {sim::Engine::Mujoco, QObject::tr("&MuJoCo (faster, soft contact)")}};
    for (const auto& [engine, label] : engines) {
        QAction* a = menu->addAction(label);
        a->setCheckable(true);
        a->setData(static_cast<int>(engine));
        group->addAction(a);
        if (!sim::engineAvailable(engine)) {
            a->setEnabled(false);
            a->setToolTip(QObject::tr("This build has no MuJoCo engine (install libmujoco-dev "
                                      "and rebuild)"));
        }
        QObject::connect(a, &QAction::triggered, document, [document, engine] {
            if (document->project().model.engine == engine)
                return;
            sim::SimModel model = document->project().model;
            model.engine = engine;
            document->setModel(model);
        });
    }
    menu->setToolTipsVisible(true);
    const auto follow = [document, group] {
        const int current = static_cast<int>(document->project().model.engine);
        for (QAction* a : group->actions())
            a->setChecked(a->data().toInt() == current);
    };
    QObject::connect(document, &ProjectDocument::modelChanged, menu, follow);
    QObject::connect(document, &ProjectDocument::projectReplaced, menu, follow);
    follow();
    return menu;
}

} // namespace gs::studio
