# SPDX-License-Identifier: Apache-2.0
# pytest: the scripts under test are plain files in scripts/, not a package.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
