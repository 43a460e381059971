<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>			
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.5" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />			
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />	
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.008">
                <pointmin x="-1" y="0" z="-0.2" />
                <pointmax x="12" y="0.37" z="0.7" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | actual | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <setmkbound mk="10" />
                    <drawbox cmt="piston">
                        <boxfill>solid</boxfill>
						<point x="-0.02" y="-0.01" z="0" />
                        <size x="0.02" y="0.39" z="0.55" />
                    </drawbox>
                    <shapeout file="piston" reset="true" />  					
					<setmkbound mk="0" />
					<drawbox>
                        <boxfill>bottom</boxfill>
						<point x="-0.5" y="-0.01" z="0" /> 
                        <size x="7.5" y="0.39" z="0.55" />
                    </drawbox>
                    <shapeout file="bottom" reset="true" />  
                    <setdrawmode mode="full" />
                    <setmkbound mk="40" />					
					<drawfilestl file="Slope.stl">
					     <drawmove x="5.95" y="0.37" z="0.0"  />
                         <drawrotate angx="0" angy="0" angz="-90" />
				    </drawfilestl>
                    <shapeout file="slope" reset="true" />
                    <setmkbound mk="50" />					
					<drawfilestl file="Blocks_3D_scaled.stl">
					     <drawmove x="5.95" y="0.37" z="0.0"  />
                         <drawrotate angx="0" angy="0" angz="-90" />
				    </drawfilestl>
					<shapeout file="blocks" reset="true" />
                    <setmkfluid mk="0" />					
                    <fillbox x="2" y="0.18" z="0.1">
                        <modefill>void</modefill>
                        <point x="-1" y="-0.01" z="-0.5" />
                        <size x="11" y="0.39" z="0.75" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0.00" finish="100" />
                <mvpredef id="1" duration="15">
                    <file name="Mov_piston.dat" fields="2" fieldtime="0" fieldx="1" />
                </mvpredef>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>	
            <gauges>
                <default>
					<savevtkpart value="true" comment="Creates VTK files for each PART (default=false)" />
					<_computedt value="0.001" comment="Time between measurements. 0:all steps (default=TimeOut)" units_comment="s" />
					<_computetime start="0.1" end="0.2" comment="Start and end of measures. (default=simulation time)" units_comment="s" />
					<output value="true" comment="Creates CSV files of measurements (default=false)" />
					<_outputdt value="0" comment="Time between output measurements. 0:all steps (default=TimeOut)" units_comment="s" />
					<_outputtime start="0" end="10" comment="Start and end of output measures. (default=simulation time)" units_comment="s" />
                </default>
                <swl name="Run-up1">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.03" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.03" z="0.62" comment="Final point" units_comment="m" />
                </swl>
                <swl name="Run-up2">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.08" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.08" z="0.62" comment="Final point" units_comment="m" />
                </swl>
                <swl name="Run-up3">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.12" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.12" z="0.62" comment="Final point" units_comment="m" />
                </swl>		
                <swl name="Run-up4">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.18" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.18" z="0.62" comment="Final point" units_comment="m" />
                </swl>						
                <swl name="Run-up5">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.23" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.23" z="0.62" comment="Final point" units_comment="m" />
                </swl>	
                <swl name="Run-up6">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.28" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.28" z="0.62" comment="Final point" units_comment="m" />
                </swl>					
                <swl name="Run-up7">
                    <pointdp coefdp="0.2" comment="Distance between check points (value=coefdp*Dp)" />
					<point0 x="5.72" y="0.33" z="0.04" comment="Initial point" units_comment="m" />
					<point2 x="6.81" y="0.33" z="0.62" comment="Final point" units_comment="m" />
                </swl>					
            </gauges>
        </special>	
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />		
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" /> % Note alpha can depend on the resolution. A value of 0.01 is recommended for near irrotational flows.
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
			<parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="20" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
			<parameter key="YPeriodicIncZ" value="0.0" comment="Increase of Z with periodic BC" units_comment="metres (m)" />			
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>			
        </parameters>
    </execution>
</case>
