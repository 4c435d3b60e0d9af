# SPDX-License-Identifier: Apache-2.0
# pytest: board/bitstream.py and board/bitstream_sim.py are plain files in
# board/, not a package.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
