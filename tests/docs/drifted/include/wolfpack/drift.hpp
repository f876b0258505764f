// A header whose documented block a test copied, before the API changed (check_doc_snippets' own test).
//
// Minimal use:
//   Thing t(1.0);
//   double v = t.value();     // the new name
//
#pragma once
