/* replay.cpp - (being written) file-replay backend */
#include "../backend.h"
namespace hal {
std::unique_ptr<Backend> makeReplayBackend() { return nullptr; }
}
