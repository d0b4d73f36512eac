// MainWindow: the tool bar, the canvas tools and the shape palettes.

#include "mainwindow/MainWindow.h"

namespace ts {

void MainWindow::createTools()
{
}

} // namespace ts
