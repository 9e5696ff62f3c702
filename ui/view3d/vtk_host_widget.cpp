#include "ui/view3d/vtk_host_widget.hpp"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <cmath>
#include <vector>

namespace ms {
namespace ui {

namespace {

// X keysym names VTK's interactor styles expect for the non-printable keys.
const char* keySym(int key) {
  switch (key) {
  case Qt::Key_Left: return "Left";
  case Qt::Key_Right: return "Right";
  case Qt::Key_Up: return "Up";
  case Qt::Key_Down: return "Down";
  case Qt::Key_Return: return "Return";
  case Qt::Key_Enter: return "KP_Enter";
  case Qt::Key_Escape: return "Escape";
  case Qt::Key_Tab: return "Tab";
  case Qt::Key_Backspace: return "BackSpace";
  case Qt::Key_Delete: return "Delete";
  case Qt::Key_Home: return "Home";
  case Qt::Key_End: return "End";
  case Qt::Key_PageUp: return "Prior";
  case Qt::Key_PageDown: return "Next";
  case Qt::Key_Space: return "space";
  case Qt::Key_Plus: return "plus";
  case Qt::Key_Minus: return "minus";
  case Qt::Key_Shift: return "Shift_L";
  case Qt::Key_Control: return "Control_L";
  case Qt::Key_Alt: return "Alt_L";
  default: return nullptr;
  }
}

} // namespace

struct VtkHostWidget::Impl {
  explicit Impl(VtkHostWidget* v) : view(v) {}
  ~Impl() {
    for (unsigned long tag : observers)
      window->RemoveObserver(tag);
    if (styleObserver) style->RemoveObserver(styleObserver);
  }

  void onMakeCurrent(vtkObject*, unsigned long, void*);
  void onIsCurrent(vtkObject*, unsigned long, void* callData);
  void onFrame(vtkObject*, unsigned long, void*);
  void onStartInteraction(vtkObject*, unsigned long, void*) { view->interactionStarted(); }

  void initializeGL();
  void cleanupGL();
  void updateSize();
  void requestRender();

  void setEventPosition(const QInputEvent* event, const QPointF& position, int repeat = 0);
  void forwardKey(QKeyEvent* event, unsigned long vtkEvent);

  VtkHostWidget* view;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkGenericRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  std::vector<unsigned long> observers;
  unsigned long styleObserver = 0;
  QMetaObject::Connection contextConnection;
  bool glReady = false;
  bool inPaint = false;
  bool renderPending = true;
  int wheelDelta = 0;
};

void VtkHostWidget::Impl::onMakeCurrent(vtkObject*, unsigned long, void*) {
  // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's cached state.
  if (QOpenGLContext* context = view->context()) context->makeCurrent(context->surface());
}

void VtkHostWidget::Impl::onIsCurrent(vtkObject*, unsigned long, void* callData) {
  QOpenGLContext* context = view->context();
  *static_cast<bool*>(callData) = context && QOpenGLContext::currentContext() == context;
}

void VtkHostWidget::Impl::onFrame(vtkObject*, unsigned long, void*) {
  if (!inPaint) view->update();
}

void VtkHostWidget::Impl::initializeGL() {
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL); // Qt leaves GL_LESS
  window->SetForceMaximumHardwareLineWidth(1);
  window->SetReadyForRendering(true);
  window->SetOwnContext(false);
  window->InitializeFromCurrentContext();
  state->Pop();
  glReady = true;
  renderPending = true;
  updateSize();
}

void VtkHostWidget::Impl::cleanupGL() {
  if (!glReady) return;
  view->makeCurrent();
  window->Finalize();
  window->SetReadyForRendering(false);
  view->doneCurrent();
  glReady = false;
}

void VtkHostWidget::Impl::updateSize() {
  const double ratio = view->devicePixelRatioF();
  interactor->UpdateSize(static_cast<int>(std::lround(view->width() * ratio)),
                         static_cast<int>(std::lround(view->height() * ratio)));
  view->sizeChanged();
  requestRender();
}

void VtkHostWidget::Impl::requestRender() {
  renderPending = true;
  view->update();
}

void VtkHostWidget::Impl::setEventPosition(const QInputEvent* event, const QPointF& position,
                                       int repeat) {
  const double ratio = view->devicePixelRatioF();
  const Qt::KeyboardModifiers modifiers = event->modifiers();
  interactor->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * ratio)),
                                       static_cast<int>(std::lround(position.y() * ratio)),
                                       modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                       modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
}

void VtkHostWidget::Impl::forwardKey(QKeyEvent* event, unsigned long vtkEvent) {
  const Qt::KeyboardModifiers modifiers = event->modifiers();
  const QString text = event->text();
  char code = 0;
  QByteArray printable;
  if (text.size() == 1 && text[0].unicode() >= 0x20 && text[0].unicode() < 0x7f) {
    code = static_cast<char>(text[0].unicode());
    if (text[0].isLetterOrNumber()) printable = text.toLatin1();
  }
  const char* sym = keySym(event->key());
  if (!sym && !printable.isEmpty()) sym = printable.constData();
  interactor->SetKeyEventInformation(modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                     modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, code,
                                     event->isAutoRepeat() ? 1 : 0, sym);
  interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
  interactor->InvokeEvent(vtkEvent, nullptr);
  if (vtkEvent == vtkCommand::KeyPressEvent && code != 0)
    interactor->InvokeEvent(vtkCommand::CharEvent, nullptr);
}

VtkHostWidget::VtkHostWidget(QWidget* parent)
    : QOpenGLWidget(parent), h(std::make_unique<Impl>(this)) {
  // Until initializeGL() there is no context: an early render would initialise GLEW without one.
  h->window->SetReadyForRendering(false);
  h->window->SetFrameBlitModeToNoBlit();
  h->window->SetMultiSamples(4);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
  setMinimumSize(64, 64);
  connect(this, &QOpenGLWidget::resized, this, [this] { h->updateSize(); });
}

VtkHostWidget::~VtkHostWidget() {
  releaseGraphics();
}

vtkGenericOpenGLRenderWindow* VtkHostWidget::renderWindow() const {
  return h->window;
}

void VtkHostWidget::finishSetup(vtkRenderer* interactive) {
  h->interactor->SetRenderWindow(h->window);
  h->interactor->SetInteractorStyle(h->style);
  h->style->SetDefaultRenderer(interactive);
  h->interactor->Initialize();
  h->observers.push_back(
      h->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, h.get(), &Impl::onMakeCurrent));
  h->observers.push_back(
      h->window->AddObserver(vtkCommand::WindowIsCurrentEvent, h.get(), &Impl::onIsCurrent));
  h->observers.push_back(
      h->window->AddObserver(vtkCommand::WindowFrameEvent, h.get(), &Impl::onFrame));
  h->styleObserver =
      h->style->AddObserver(vtkCommand::StartInteractionEvent, h.get(), &Impl::onStartInteraction);
}

void VtkHostWidget::releaseGraphics() {
  disconnect(h->contextConnection);
  h->cleanupGL();
}

void VtkHostWidget::requestRender() {
  h->requestRender();
}

QImage VtkHostWidget::renderImage() {
  return grabFramebuffer();
}

void VtkHostWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(8);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

void VtkHostWidget::initializeGL() {
  disconnect(h->contextConnection);
  h->contextConnection = connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { h->cleanupGL(); },
      Qt::DirectConnection);
  h->initializeGL();
}

void VtkHostWidget::paintGL() {
  if (!h->glReady) return;
  vtkGenericOpenGLRenderWindow* window = h->window;
  vtkOpenGLState* state = window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  if (h->renderPending) {
    h->renderPending = false;
    h->inPaint = true;
    beforeRender();
    window->Render();
    h->inPaint = false;
  }

  const double ratio = devicePixelRatioF();
  const int width = static_cast<int>(std::lround(this->width() * ratio));
  const int height = static_cast<int>(std::lround(this->height() * ratio));
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  unsigned int drawBuffer = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &drawBuffer);
  state->vtkglDisable(GL_SCISSOR_TEST);
  int* source = window->GetRenderFramebuffer()->GetLastSize();
  window->BlitDisplayFramebuffer(0, 0, 0, source[0], source[1], 0, 0, width, height,
                                 GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // Mesa shows the widget translucent where VTK left the alpha channel at 0.
  state->vtkglViewport(0, 0, width, height);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->Pop();
  QMetaObject::invokeMethod(this, &VtkHostWidget::rendered, Qt::QueuedConnection);
}

void VtkHostWidget::mousePressEvent(QMouseEvent* event) {
  h->setEventPosition(event, event->position());
  switch (event->button()) {
  case Qt::LeftButton: h->interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
  case Qt::MiddleButton: h->interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
  case Qt::RightButton: h->interactor->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
  default: break;
  }
}

void VtkHostWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  h->setEventPosition(event, event->position(), 1);
  switch (event->button()) {
  case Qt::LeftButton: h->interactor->InvokeEvent(vtkCommand::LeftButtonDoubleClickEvent); break;
  case Qt::MiddleButton:
    h->interactor->InvokeEvent(vtkCommand::MiddleButtonDoubleClickEvent);
    break;
  case Qt::RightButton: h->interactor->InvokeEvent(vtkCommand::RightButtonDoubleClickEvent); break;
  default: break;
  }
}

void VtkHostWidget::mouseReleaseEvent(QMouseEvent* event) {
  h->setEventPosition(event, event->position());
  switch (event->button()) {
  case Qt::LeftButton: h->interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
  case Qt::MiddleButton: h->interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
  case Qt::RightButton: h->interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
  default: break;
  }
}

void VtkHostWidget::mouseMoveEvent(QMouseEvent* event) {
  h->setEventPosition(event, event->position());
  h->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
}

void VtkHostWidget::wheelEvent(QWheelEvent* event) {
  h->setEventPosition(event, event->position());
  h->wheelDelta += event->angleDelta().y();
  for (; h->wheelDelta >= 120; h->wheelDelta -= 120)
    h->interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  for (; h->wheelDelta <= -120; h->wheelDelta += 120)
    h->interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  event->accept();
}

void VtkHostWidget::keyPressEvent(QKeyEvent* event) {
  h->forwardKey(event, vtkCommand::KeyPressEvent);
}

void VtkHostWidget::keyReleaseEvent(QKeyEvent* event) {
  h->forwardKey(event, vtkCommand::KeyReleaseEvent);
}

void VtkHostWidget::enterEvent(QEnterEvent* event) {
  h->setEventPosition(event, event->position());
  h->interactor->InvokeEvent(vtkCommand::EnterEvent);
}

void VtkHostWidget::leaveEvent(QEvent* event) {
  Q_UNUSED(event);
  h->interactor->InvokeEvent(vtkCommand::LeaveEvent);
}

} // namespace ui
} // namespace ms
