// Everything of the dataset library in one include.
#pragma once

#include "afford_dataset/error.hpp"
#include "afford_dataset/feature_layout.hpp"
#include "afford_dataset/folds.hpp"
#include "afford_dataset/label_files.hpp"
#include "afford_dataset/labels.hpp"
#include "afford_dataset/mat_file.hpp"
#include "afford_dataset/summary.hpp"
#include "afford_dataset/text_format.hpp"
#include "afford_dataset/video.hpp"
