"""The configuration folder: where it is (location), which file holds what (folder), and the
settings of the nodes a real cell deploys (nodes).

The twin extends the folder with its own files (cobot_twin.config); nothing here knows them.
"""
