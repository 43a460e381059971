<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="1" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="0.91924" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.1" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointmin x="-0.2" y="1" z="-0.2" />
                <pointmax x="4.15" y="1" z="4.15" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!---Phase 1--->
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="4" y="2" z="0.5" />
                    </drawbox>
                    <!---Phase 2--->
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.50" />
                        <size x="1" y="2" z="0.25" />
                    </drawbox>
                    <!---Phase 3--->
                    <setmkfluid mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.750" />
                        <size x="0.5" y="2" z="0.25" />
                    </drawbox>
                    <!---wall boundaries--->
                    <setmkbound mk="11" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="4.0" y="2" z="0.04" />
                    </drawbox>
                    <setmkbound mk="12" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.04" y="2" z="1.25" />
                    </drawbox>
                    <setmkbound mk="13" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="3.96" y="0" z="0" />
                        <size x="0.04" y="2" z="1.25" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <nnphases>%Defines non-newtonian phases parameters
                <phase mkfluid="0">
                    <rhop value="2000" comment="Density of the phase" />
                    <visco value="0.2" comment="Kinematic viscosity (or consistency index) value for phase (m2/s)" />
                    <tau_yield value="0.0001" comment="Specific yield stress of phase (Pa m3/kg)" />
                    <HBP_m value="100" comment="Use 0 to reduce Newtonian liquid, order of 10 for power law and order of 100 for Bingham (sec) " />
                    <HBP_n value="1.5" comment="Use 1 to reduce to Newtonian, <1 for shear thinning >1 for shear thickenning " />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
                <phase mkfluid="1">
                    <rhop value="1500" comment="Density of the phase" />
                    <visco value="0.1" comment="Kinematic viscosity (or consistency index) value for phase (m2/s)" />
                    <tau_yield value="0.001" comment="Specific yield stress of phase (Pa m3/kg)" />
                    <HBP_m value="10" comment="Use 0 to reduce Newtonian liquid, order of 10 for power law and order of 100 for Bingham (sec) " />
                    <HBP_n value="1" comment="Use 1 to reduce to Newtonian, HBP_n<1 for shear thinning HBP_n>1 for shear thickenning " />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
                <phase mkfluid="2">
                    <rhop value="1000" comment="Density of the phase" />
                    <visco value="0.05" comment="Kinematic viscosity (or consistency index) value for phase (m2/s)" />
                    <tau_yield value="0.0005" comment="Specific yield stress of phase (Pa m3/kg)" />
                    <HBP_m value="0" comment="Use 0 to reduce Newtonian liquid, order of 10 for power law and order of 100 for Bingham (sec) " />
                    <HBP_n value="1" comment="Use 1 to reduce to Newtonian, HBP_n<1 for shear thinning HBP_n>1 for shear thickenning " />
                    <phasetype value="0" comment="Non-Newtonian=0 only option in v5.0" />
                </phase>
            </nnphases>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            %Choice of reology treatment, velocity gradient calculation and viscosity treatment  
            <parameter key="RheologyTreatment" value="2" comment="Reology formulation 1:Single-phase classic, 2: Single and multi-phase" />
            <parameter key="VelocityGradientType" value="1" comment="Velocity gradient formulation 1:FDA, 2:SPH" />
            <parameter key="ViscoTreatment" value="2" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS, 3:Constitutive  eq." />
            %Wall boundary viscosity or/and artificial viscosity if ViscoTreatment is 1:Artificial 
            <parameter key="Visco" value="0.05" comment="Viscosity value" />	% Note alpha can depend on the resolution when using artificial viscosity		
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="3" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="3" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-10" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="RelaxationDt" value="0.2" comment="Relaxation parameter for the viscous time step restricition(default=0.2)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="%/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="500" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="3000" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
