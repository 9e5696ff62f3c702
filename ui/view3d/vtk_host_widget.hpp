#pragma once
/// \file
/// A Qt 6 widget that hosts VTK rendering: a QOpenGLWidget driving a
/// vtkGenericOpenGLRenderWindow on the widget's own context (Debian's VTK Qt module is built
/// for Qt 5). VTK draws into its own framebuffer; paintGL() blits that image into the widget.
/// Mouse, wheel and key events go to a trackball-camera interactor. The recipe and its pitfalls
/// are in ../shared/design/vtk-in-qt6.md. No VTK header is included here.
///
/// A view derives from it (RobotView, which hosts a RobotScene), adds its scene's renderers to
/// renderWindow() in its constructor and then calls finishSetup(); its destructor calls
/// releaseGraphics() before its VTK objects go.
///
/// Before the QApplication is constructed, call setDefaultSurfaceFormat() (or set an
/// equivalent QSurfaceFormat yourself): VTK needs an OpenGL 3.2 core profile context.

#include <QImage>
#include <QOpenGLWidget>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace ms {
namespace ui {

class VtkHostWidget : public QOpenGLWidget {
  Q_OBJECT

public:
  explicit VtkHostWidget(QWidget* parent = nullptr);
  ~VtkHostWidget() override;

  /// Sets the process-wide default QSurfaceFormat VTK needs (OpenGL 3.2 core, double buffered,
  /// RGBA 8, depth 8, no stencil, no multisampling). Call before constructing QApplication.
  static void setDefaultSurfaceFormat();

  /// Renders the current scene and returns the image (a grabFramebuffer() wrapper).
  QImage renderImage();
  /// Asks for a render at the next paint.
  void requestRender();

signals:
  /// Emitted (queued) after a frame was drawn into the widget.
  void rendered();

protected:
  vtkGenericOpenGLRenderWindow* renderWindow() const;
  /// Connects the interactor (its camera style works on `interactive`) and the window's
  /// callbacks; call once, after adding the renderers.
  void finishSetup(vtkRenderer* interactive);
  /// Releases VTK's OpenGL resources while the context can still be made current (idempotent).
  void releaseGraphics();

  /// Hooks for the scene: just before VTK renders; after the widget's size changed; when the
  /// user starts moving the camera.
  virtual void beforeRender() {}
  virtual void sizeChanged() {}
  virtual void interactionStarted() {}

  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  struct Impl;
  std::unique_ptr<Impl> h;
};

} // namespace ui
} // namespace ms
