#pragma once
// Internal to render/: VTK reports a reader's or writer's trouble as error
// events, printed to stderr unless someone listens. Listening on the one
// algorithm (and its executive) keeps the first message for our exception
// and touches no global VTK setting (no vtkObject::GlobalWarningDisplayOff).
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <algorithm>
#include <cctype>
#include <string>

namespace gfem::render::detail {

class VtkErrors {
 public:
  VtkErrors() {
    callback_->SetClientData(&first_);
    callback_->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* first = static_cast<std::string*>(client);
      if (first && first->empty() && call) *first = static_cast<const char*>(call);
    });
  }
  // The observed objects hold the callback by reference count and may
  // outlive this; after it they report into nothing rather than freed memory.
  ~VtkErrors() { callback_->SetClientData(nullptr); }
  VtkErrors(const VtkErrors&) = delete;
  VtkErrors& operator=(const VtkErrors&) = delete;

  void observe(vtkObject& object) { object.AddObserver(vtkCommand::ErrorEvent, callback_); }
  // The executive reports the algorithm's failure once more, on itself.
  void observe(vtkAlgorithm& algorithm) {
    algorithm.AddObserver(vtkCommand::ErrorEvent, callback_);
    algorithm.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback_);
  }
  // For objects an algorithm makes inside itself (an XML reader's parser).
  vtkCommand* command() const { return callback_.Get(); }

  bool any() const { return !first_.empty(); }
  // The first message without VTK's "ERROR: In file.cxx, line N" and
  // "vtkClass (0x...): " prefixes, on one line: what is left is about the file.
  std::string message() const {
    std::string text = first_;
    const std::size_t object = text.find(" (0x");
    if (object != std::string::npos) {
      const std::size_t colon = text.find("): ", object);
      if (colon != std::string::npos) text.erase(0, colon + 3);
    }
    std::replace(text.begin(), text.end(), '\n', ' ');
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text;
  }

 private:
  std::string first_;
  vtkNew<vtkCallbackCommand> callback_;
};

}  // namespace gfem::render::detail
