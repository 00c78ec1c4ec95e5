"""The one mapping from the names in platebif's files to Python attributes.

Every JSON field and CSV column keeps its name (docs/outputs.md) as a record's
attribute, a structured array's field and a DataFrame's column, with these
exceptions only:

* ``lambda`` (the dimensionless load p or gamma^2), a Python keyword, is the
  attribute ``lambda_``; as an array field or column, and as a record's key,
  it stays ``lambda`` (``record['lambda']`` works as well);
* ``lambda_physical``, the branch CSVs' name before schema platebif/2, is read
  as ``physical``;
* a branch is named by its label (``primary``, ``bif1+``, ``bif1+.2-``), never
  by its file name (``branch_1_bif1+.csv``).
"""

# JSON/CSV name -> attribute name, where they differ.
ATTRIBUTE_OF = {"lambda": "lambda_"}
# Old CSV column name -> today's (docs/outputs.md, Schema).
COLUMN_RENAMES = {"lambda_physical": "physical"}
NAME_OF = {attribute: name for name, attribute in ATTRIBUTE_OF.items()}


def attribute_name(name):
    """The attribute under which a file's field `name` is found."""
    return ATTRIBUTE_OF.get(name, name)


def field_name(attribute):
    """The file's field name behind attribute `attribute`."""
    return NAME_OF.get(attribute, attribute)
