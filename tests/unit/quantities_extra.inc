/* quantities_extra.inc — one more row of the table of per-packing
 * quantities (src/analysis/quantities.c), for test_quantity_added.c only:
 * the mean normal force over all contacts, as a quantity that goes into
 * every table.  A real new quantity is a row like it in quantities.c. */
{.name = "test_q", .doc = "E<d>^2, mean normal force over all contacts (a test quantity)",
 .kind = JAM_Q_REAL, .at = AT(mean_fn_all),
 .point = 13, .point_doc = "E<d>^2, mean normal force over all contacts",
 .zero = 18, .beta_hertz = THIRD, .zero_doc = "mean normal force over all contacts",
 .protocol = 11, .protocol_doc = "E<d>^2, mean normal force over all contacts", .trend = 1},
