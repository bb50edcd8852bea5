#pragma once
// Shared by the panel tests: a scene with a real ShapeSource (the document tests' one).
#include "../document/document_test_util.h"
