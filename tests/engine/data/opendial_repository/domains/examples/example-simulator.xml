<?xml version="1.0" encoding="UTF-8"?>
<domain>

	<!-- Parameter used for the error model -->
	<parameters>
		<variable id="error">
			<distrib type="dirichlet">
				<alpha>4</alpha>
				<alpha>2</alpha>
				<alpha>1</alpha>
			</distrib>
		</variable>
	</parameters>


	<!--  Reward model -->
	<model trigger="a_m">

		<rule>
			<case>
				<condition>
					<if var="a_u" value="Request({X})" />
					<if var="a_m" value="Move({X})" />
				</condition>
				<effect util="0.5" />
			</case>
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
				</condition>
				<effect util="0.2" />
			</case>
			<case>
				<condition>
					<if var="a_u" value="None" relation="!=" />
				</condition>
				<effect util="-0.5" />
			</case>
		</rule>

	</model>


	<!--  Simulator model for the next action -->
	<model trigger="a_m">

		<rule>
			<case>
				<condition>
					<if var="a_m" value="AskRepeat" />
					<if var="a_u" relation="!=" value="None" />
				</condition>
				<effect prob="0.9">
					<set var="a_u" value="{a_u}" />
				</effect>
			</case>
			<case>
				<effect prob="0.2">
					<set var="a_u" value="Request(Left)" />
				</effect>
				<effect prob="0.2">
					<set var="a_u" value="Request(Right)" />
				</effect>
				<effect prob="0.2">
					<set var="a_u" value="Request(Forward)" />
				</effect>
				<effect prob="0.2">
					<set var="a_u" value="Request(Backward)" />
				</effect>
			</case>
		</rule>


		<!-- Pick up some other user act at random (used for the error model) -->
		<rule>
			<case>
				<effect prob="0.2">
					<set var="a_uother" value="Request(Left)" />
				</effect>
				<effect prob="0.2">
					<set var="a_uother" value="Request(Right)" />
				</effect>
				<effect prob="0.2">
					<set var="a_uother" value="Request(Forward)" />
				</effect>
				<effect prob="0.2">
					<set var="a_uother" value="Request(Backward)" />
				</effect>
			</case>
		</rule>


	</model>


	<!--  Error model -->
	<model name="errormodel" trigger="a_u">
		<rule>
			<case>
				<effect prob="error[0]">
					<set var="a_u^o" value="{a_u}" />
				</effect>
				<effect prob="error[1]">
					<set var="a_u^o" value="{a_uother}" />
				</effect>
			</case>
		</rule>

	</model>
	
	
	<!--  Changing the inputs and outputs for the simulation -->
	<settings>
		<user>a_u</user>
		<system>a_m</system>
	</settings>

</domain>