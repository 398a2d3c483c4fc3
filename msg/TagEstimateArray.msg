# All tags tracked by tag_localizer. frame_id: the map frame.
Header header
TagEstimate[] estimates
