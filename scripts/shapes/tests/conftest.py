import os
import sys

# The package lives in scripts/shapes; make `import shapes` work from any working directory.
sys.path.insert(0, os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
