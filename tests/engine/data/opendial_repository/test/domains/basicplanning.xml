<?xml version="1.0" encoding="UTF-8"?>
<domain>

	<initialstate>

		<variable id="a_u">
			<value prob="0.4">Ask(Coffee)</value>
		</variable>

	</initialstate>


	<model type="update" trigger="a_u">

		<rule>
			<case>
				<condition>
					<if var="a_u" value="Ask({X})" />
				</condition>
				<effect prob="1.0">
					<set var="i_u" value="Want({X})" />
				</effect>
			</case>
		</rule>



	</model>

	<model type="decision" trigger="i_u">

		<rule id="doright">
			<case>
				<condition>
					<if var="i_u" value="Want({X})" />
				</condition>
				<effect util="2">
					<set var="a_m" value="Do({X})" />
				</effect>
			</case>
		</rule>

		<rule id="dowrong">
			<case>
				<condition>
					<if var="i_u" value="Want({X})" relation="!=" />
				</condition>
				<effect util="-2">
					<set var="a_m" value="Do({X})" />
				</effect>
			</case>
		</rule>

		<rule id="repeat">
			<case>
				<condition>
					<if var="i_u" value="Want({X})" />
				</condition>
				<effect util="-0.2">
					<set var="a_m" value="AskRepeat" />
				</effect>
			</case>
			<case>
				<effect util="-0.3">
					<set var="a_m" value="AskRepeat" />
				</effect>
			</case>
		</rule>

	</model>


	<model type="prediction" trigger="a_m">
		<rule id="predictau">
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
				</condition>
				<effect prob="0.95">
					<set var="a_u^p" var2="a_u" />
				</effect>
			</case>
		</rule>
	</model>


</domain>