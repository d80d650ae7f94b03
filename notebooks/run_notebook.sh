#!/bin/sh
# Execute a notebook headless with Debian's Python and its "python3" kernel.
#
#   run_notebook.sh PYTHON NOTEBOOK.ipynb OUTPUT_DIR SELM_OUTPUT.h5
#
# PYTHON must be the interpreter that has nbconvert, ipykernel, numpy, h5py and
# matplotlib (/usr/bin/python3 on Debian). The executed copy is written to
# OUTPUT_DIR/<name>.out.ipynb and the figures to OUTPUT_DIR; the notebook reads
# SELM_OUTPUT.h5 (an output file, or for rheology.ipynb a sweep directory), which
# it finds in the environment variable SELM_OUTPUT. The directory of this script (where selmio.py lives) is put on
# PYTHONPATH. Any failing cell makes nbconvert, and so this script, fail.
set -eu
if [ $# -ne 4 ]; then
  echo "usage: $0 PYTHON NOTEBOOK.ipynb OUTPUT_DIR SELM_OUTPUT.h5" >&2
  exit 2
fi
py=$1 nb=$2 outdir=$3 h5=$4
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$nb" .ipynb)
mkdir -p "$outdir"
# The kernel spec "python3" resolves through PATH on some installs: put /usr/bin first.
PATH=/usr/bin:$PATH
SELM_OUTPUT=$h5
SELM_FIGDIR=$outdir
PYTHONPATH=$here${PYTHONPATH:+:$PYTHONPATH}
PYTHONDONTWRITEBYTECODE=1       # keep the source tree clean
PYDEVD_DISABLE_FILE_VALIDATION=1 # silence ipykernel's debugger warning
MPLBACKEND=Agg
export PATH SELM_OUTPUT SELM_FIGDIR PYTHONPATH PYTHONDONTWRITEBYTECODE \
  PYDEVD_DISABLE_FILE_VALIDATION MPLBACKEND
exec "$py" -m nbconvert --to notebook --execute \
  --ExecutePreprocessor.kernel_name=python3 --ExecutePreprocessor.timeout=600 \
  --output-dir "$outdir" --output "$name.out.ipynb" "$nb"
