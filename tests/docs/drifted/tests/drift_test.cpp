// The copy of drift.hpp's block, still with the old name: the check must refuse it.
// (Not compiled: tests/docs/drifted is input for cmake/check_doc_snippets.cmake only.)
void drifted() {
  // doc-snippet: include/wolfpack/drift.hpp
  Thing t(1.0);
  double v = t.get();     // the old name
  // doc-snippet-end
}
