"""ROS-free core of hdrrt_ros: every algorithm of [1], testable without ROS.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE Transactions on
    Systems, Man, and Cybernetics: Systems, 2019.
"""
