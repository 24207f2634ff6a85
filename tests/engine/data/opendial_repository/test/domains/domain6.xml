<?xml version="1.0" encoding="UTF-8"?>

<domain>

	<initialstate>


	</initialstate>

	<model type="update" trigger="">

		<rule>

		</rule>

	</model>

</domain>