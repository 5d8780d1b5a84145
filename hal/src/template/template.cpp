/* template.cpp - (being written) skeleton backend */
#include "../backend.h"
namespace hal {
std::unique_ptr<Backend> makeTemplateBackend() { return nullptr; }
}
